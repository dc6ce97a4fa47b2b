// The Backend contract, run against every backend: LMDB and in-memory.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <thread>

#include "vcs/store/LmdbBackend.h"
#include "vcs/store/MemoryBackend.h"

namespace mvcs::vcs {
namespace {

struct BackendFactory {
  const char* name;
  std::function<std::unique_ptr<Backend>(const std::filesystem::path&)> make;
};

class BackendContract : public ::testing::TestWithParam<BackendFactory> {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("mvcs-backend-" + std::to_string(::getpid()) + "-" +
                                                     ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    backend_ = GetParam().make(dir_);
  }
  void TearDown() override {
    backend_.reset();
    std::filesystem::remove_all(dir_);
  }
  std::filesystem::path dir_;
  std::unique_ptr<Backend> backend_;
};

TEST_P(BackendContract, CommittedWritesAreVisibleAndUncommittedOnesVanish) {
  {
    auto t = backend_->begin(true);
    t->put(Table::Refs, "a", "1");
    EXPECT_EQ(t->get(Table::Refs, "a"), "1");  // a transaction sees its own writes
    t->commit();
  }
  {
    auto t = backend_->begin(true);
    t->put(Table::Refs, "b", "2");
    t->erase(Table::Refs, "a");
  }  // destroyed without commit
  auto r = backend_->begin(false);
  EXPECT_EQ(r->get(Table::Refs, "a"), "1");
  EXPECT_FALSE(r->get(Table::Refs, "b"));
}

TEST_P(BackendContract, TablesAreSeparateAndScanIsOrderedByPrefix) {
  auto t = backend_->begin(true);
  t->put(Table::Refs, "refs/heads/b", "x");
  t->put(Table::Refs, "refs/heads/a", "y");
  t->put(Table::Refs, "refs/tags/v", "z");
  t->put(Table::Index, "refs/heads/c", "other table");
  t->commit();
  auto r = backend_->begin(false);
  std::vector<std::string> keys;
  r->scan(Table::Refs, "refs/heads/", [&](std::string_view k, std::string_view) {
    keys.emplace_back(k);
    return true;
  });
  EXPECT_EQ(keys, (std::vector<std::string>{"refs/heads/a", "refs/heads/b"}));
}

TEST_P(BackendContract, ReadersKeepTheirSnapshotWhileAWriterCommits) {
  {
    auto t = backend_->begin(true);
    t->put(Table::Objects, "k", "old");
    t->commit();
  }
  auto reader = backend_->begin(false);
  {
    auto t = backend_->begin(true);
    t->put(Table::Objects, "k", "new");
    t->commit();
  }
  EXPECT_EQ(reader->get(Table::Objects, "k"), "old");
  EXPECT_EQ(backend_->begin(false)->get(Table::Objects, "k"), "new");
}

TEST_P(BackendContract, WritersTakeTurns) {
  {
    auto t = backend_->begin(true);
    t->put(Table::State, "n", "0");
    t->commit();
  }
  // Read-modify-write from two threads: serialized writers never lose an increment.
  auto bump = [&] {
    for (int i = 0; i < 50; ++i) {
      auto t = backend_->begin(true);
      int n = std::stoi(*t->get(Table::State, "n"));
      t->put(Table::State, "n", std::to_string(n + 1));
      t->commit();
    }
  };
  std::thread a(bump), b(bump);
  a.join();
  b.join();
  EXPECT_EQ(backend_->begin(false)->get(Table::State, "n"), "100");
}

TEST_P(BackendContract, HoldsMoreThanAnyFixedMap) {
  // Larger than LMDB's default 10 MiB map; the LMDB case starts at 1 MiB and must grow.
  std::string big(1 << 20, 'x');
  auto t = backend_->begin(true);
  for (int i = 0; i < 64; ++i) {
    big[0] = char(i);
    t->put(Table::Objects, "obj" + std::to_string(i), big);
  }
  t->commit();
  EXPECT_EQ(backend_->begin(false)->get(Table::Objects, "obj63")->size(), big.size());
}

INSTANTIATE_TEST_SUITE_P(
    AllBackends, BackendContract,
    ::testing::Values(BackendFactory{"lmdb", [](const std::filesystem::path& d) -> std::unique_ptr<Backend> {
                        return LmdbBackend::open(d, true, LmdbOptions{.initial_map = size_t(1) << 20});
                      }},
                      BackendFactory{"memory", [](const std::filesystem::path&) -> std::unique_ptr<Backend> {
                        return std::make_unique<MemoryBackend>();
                      }}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace mvcs::vcs
