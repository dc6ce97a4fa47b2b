// Red team (issue 14, item 4): growing a full LMDB map under concurrent writers. The map
// starts tiny (LmdbBackend::open's initial_map) so that transactions must grow it; a
// transaction that grows it replays its writes, and no other writer may commit between
// what it read and what it writes. Before the fix the replay let LMDB's lock go: another
// writer's commit in that window was overwritten ("lost") or made the grower's
// compare-and-swap fail ("ref moved meanwhile").
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "vcs/store/LmdbBackend.h"
#include "tests/TestPath.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

constexpr LmdbOptions kTinyMap{.initial_map = size_t(64) << 10};

class LmdbGrowth : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_path("lmdb");
    auto b = LmdbBackend::open(dir_, true, kTinyMap);
    auto t = b->begin(true);
    t->put(Table::State, "counter", "0");
    t->commit();
  }
  void TearDown() override { fs::remove_all(dir_); }
  int counter() {
    auto b = LmdbBackend::open(dir_, false, kTinyMap);
    return std::stoi(*b->begin(false)->get(Table::State, "counter"));
  }
  // Runs `body` in a child process; returns its pid. The child exits 0 unless body throws.
  template <class F>
  static pid_t child(F body) {
    pid_t pid = ::fork();
    if (pid == 0) {
      try {
        body();
      } catch (...) {
        ::_exit(1);
      }
      ::_exit(0);
    }
    return pid;
  }
  static int wait_for(pid_t pid) {
    int status = 0;
    ::waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  fs::path dir_;
};

// One writer grows the map while another waits for the lock: the waiter's increment comes
// after the grower's, never in the middle of it.
TEST_F(LmdbGrowth, AWriterWaitingWhileTheMapGrowsCommitsAfterTheGrowerNotInside) {
  int go[2];
  ASSERT_EQ(::pipe(go), 0);
  pid_t waiter = child([&] {
    ::close(go[1]);
    auto b = LmdbBackend::open(dir_, false, kTinyMap);
    char c;
    if (::read(go[0], &c, 1) != 1) throw std::runtime_error("no go");
    auto t = b->begin(true);  // waits: the parent holds the writer lock
    int n = std::stoi(*t->get(Table::State, "counter"));
    t->put(Table::State, "counter", std::to_string(n + 1));
    t->commit();
  });
  ::close(go[0]);
  auto b = LmdbBackend::open(dir_, false, kTinyMap);
  {
    auto t = b->begin(true);
    int n = std::stoi(*t->get(Table::State, "counter"));
    t->put(Table::State, "counter", std::to_string(n + 1));
    ASSERT_EQ(::write(go[1], "x", 1), 1);
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the waiter is in begin() by now
    t->put(Table::Objects, "big", std::string(size_t(4) << 20, 'x'));  // the map must grow
    // A compare-and-swap after the growth still sees what this transaction read.
    EXPECT_EQ(t->get(Table::State, "counter"), std::to_string(n + 1));
    t->commit();
  }
  ::close(go[1]);
  EXPECT_EQ(wait_for(waiter), 0);
  EXPECT_EQ(counter(), 2) << "an increment was lost to the replay";
}

// Several processes increment a counter with compare-and-swap, each transaction writing a
// value large enough to grow the map now and then: every increment lands exactly once.
TEST_F(LmdbGrowth, ConcurrentWritersGrowingTheMapLoseNoIncrement) {
  constexpr int kWriters = 3, kEach = 20;
  std::vector<pid_t> pids;
  for (int w = 0; w < kWriters; ++w)
    pids.push_back(child([&, w] {
      auto b = LmdbBackend::open(dir_, false, kTinyMap);
      for (int i = 0; i < kEach; ++i) {
        auto t = b->begin(true);
        std::string seen = *t->get(Table::State, "counter");
        t->put(Table::Objects, "w" + std::to_string(w) + "-" + std::to_string(i),
               std::string(size_t(16 + 8 * i) << 10, char('a' + w)));
        if (*t->get(Table::State, "counter") != seen) throw std::runtime_error("moved meanwhile");
        t->put(Table::State, "counter", std::to_string(std::stoi(seen) + 1));
        t->commit();
      }
    }));
  for (pid_t p : pids) EXPECT_EQ(wait_for(p), 0) << "a writer saw the counter move inside its transaction";
  EXPECT_EQ(counter(), kWriters * kEach);
  auto b = LmdbBackend::open(dir_, false, kTinyMap);
  auto r = b->begin(false);
  for (int w = 0; w < kWriters; ++w)
    for (int i = 0; i < kEach; ++i)
      EXPECT_EQ(r->get(Table::Objects, "w" + std::to_string(w) + "-" + std::to_string(i))->size(),
                size_t(16 + 8 * i) << 10);
}

// Reader slots (lock.mdb): a work-tree command opens with LMDB's default table, a server
// with kServerReaders; whoever opens first sizes the table, and either order works.
class LmdbReaders : public LmdbGrowth {
 protected:
  static constexpr LmdbOptions kServer{.max_readers = kServerReaders};
  uintmax_t lock_bytes() const { return fs::file_size(dir_ / "lock.mdb"); }
};

TEST_F(LmdbReaders, AWorkTreeTableIsSmallAndAServerEnlargesItWhenNobodyHasTheStoreOpen) {
  {
    auto b = LmdbBackend::open(dir_, false);
    EXPECT_EQ(b->max_readers(), kWorkTreeReaders);
  }
  EXPECT_LT(lock_bytes(), 9000u) << "a work tree's lock.mdb is LMDB's default size";
  auto server = LmdbBackend::open(dir_, false, kServer);
  EXPECT_EQ(server->max_readers(), kServerReaders);
  EXPECT_GT(lock_bytes(), 32000u);
  // More readers at once than the work-tree table has slots.
  std::vector<std::unique_ptr<Transaction>> readers;
  for (int i = 0; i < 300; ++i) {
    readers.push_back(server->begin(false));
    ASSERT_EQ(readers.back()->get(Table::State, "counter"), "0");
  }
  // A work-tree command meanwhile adopts the server's table and reads.
  pid_t wt = child([&] {
    auto b = LmdbBackend::open(dir_, false);
    if (b->max_readers() != kServerReaders || b->begin(false)->get(Table::State, "counter") != "0")
      throw std::runtime_error("wrong table");
  });
  EXPECT_EQ(wait_for(wt), 0);
}

TEST_F(LmdbReaders, AServerOpeningWhileAWorkTreeCommandHoldsTheStoreWaitsForFreeSlots) {
  int ready[2], go[2];
  ASSERT_EQ(::pipe(ready), 0);
  ASSERT_EQ(::pipe(go), 0);
  pid_t wt = child([&] {
    auto b = LmdbBackend::open(dir_, false);
    auto t = b->begin(false);  // holds a slot, and the table at its size, until told
    if (::write(ready[1], "r", 1) != 1) throw std::runtime_error("no ready");
    char c;
    if (::read(go[0], &c, 1) != 1) throw std::runtime_error("no go");
  });
  char c;
  ASSERT_EQ(::read(ready[0], &c, 1), 1);
  {
    auto server = LmdbBackend::open(dir_, false, kServer);
    EXPECT_EQ(server->max_readers(), kWorkTreeReaders) << "a table in use is adopted, not resized";
    // 200 short readers on 125 free slots: those that find none wait, none fails.
    std::atomic<int> ok{0};
    std::vector<std::thread> threads;
    for (int i = 0; i < 200; ++i)
      threads.emplace_back([&] {
        try {
          auto t = server->begin(false);
          if (t->get(Table::State, "counter") == "0") ++ok;
          std::this_thread::sleep_for(std::chrono::milliseconds(20));
        } catch (const StorageError&) {
        }
      });
    for (auto& t : threads) t.join();
    EXPECT_EQ(ok.load(), 200);
  }
  // Slots held without end: the wait is bounded and the error says what ran out.
  LmdbOptions impatient = kServer;
  impatient.reader_wait = std::chrono::milliseconds(100);
  auto server = LmdbBackend::open(dir_, false, impatient);
  std::vector<std::unique_ptr<Transaction>> held;
  try {
    for (int i = 0; i < 200; ++i) held.push_back(server->begin(false));
    ADD_FAILURE() << "200 readers fit a 126-slot table";
  } catch (const StorageError& e) {
    EXPECT_NE(std::string(e.what()).find("reader slots"), std::string::npos) << e.what();
  }
  EXPECT_EQ(held.size(), kWorkTreeReaders - 1) << "every slot but the work-tree command's";
  ASSERT_EQ(::write(go[1], "g", 1), 1);
  EXPECT_EQ(wait_for(wt), 0);
}

TEST_F(LmdbReaders, CompactShrinksATableAServerEnlarged) {
  LmdbBackend::open(dir_, false, kServer).reset();
  EXPECT_GT(lock_bytes(), 32000u);
  auto b = LmdbBackend::open(dir_, false);
  EXPECT_EQ(b->max_readers(), kServerReaders) << "adopted while the file is that size";
  ASSERT_TRUE(b->compact());
  EXPECT_EQ(b->max_readers(), kWorkTreeReaders);
  EXPECT_LT(lock_bytes(), 9000u);
  EXPECT_EQ(b->begin(false)->get(Table::State, "counter"), "0");
}

}  // namespace
}  // namespace mvcs::vcs
