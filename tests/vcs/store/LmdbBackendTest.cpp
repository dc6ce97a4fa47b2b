// Red team (issue 14, item 4): growing a full LMDB map under concurrent writers. The map
// starts tiny (LmdbBackend::open's initial_map) so that transactions must grow it; a
// transaction that grows it replays its writes, and no other writer may commit between
// what it read and what it writes. Before the fix the replay let LMDB's lock go: another
// writer's commit in that window was overwritten ("lost") or made the grower's
// compare-and-swap fail ("ref moved meanwhile").
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "vcs/store/LmdbBackend.h"
#include "tests/TestPath.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

constexpr size_t kTinyMap = size_t(64) << 10;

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

}  // namespace
}  // namespace mvcs::vcs
