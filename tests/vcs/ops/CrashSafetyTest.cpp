// End-to-end crash safety and concurrency through the real CLI: a `mvcs` process killed
// with SIGKILL at any moment leaves the repository in the state before or the state after
// its operation, never a half state, and fsck passes; concurrent writers never lose work.
#include <gtest/gtest.h>

#include <set>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

const char* kBig = "meshes/derived_ogre_subdiv1.obj";  // 18 MB, ~0.5 s to commit
const char* kSmall = "meshes/c3d_suzanne.obj";

struct RepoState {
  std::vector<std::string> ids;  // log, newest first
  Json status;
};

RepoState state_of(CliHarness& h) { return {h.commit_ids(), h.status_json()}; }

std::string paths_of(const Json& changes) {
  std::string s;
  for (const auto& c : changes) s += c.at("path").get<std::string>() + ":" + c.at("status").get<std::string>() + " ";
  return s;
}

void expect_fsck_clean(CliHarness& h) {
  CliResult f = h.run({"fsck"});
  EXPECT_EQ(f.exit, 0) << f.describe();
  EXPECT_FALSE(contains(f.out, "error:")) << f.out;
}

void sleep_ms(int ms) { std::this_thread::sleep_for(std::chrono::milliseconds(ms)); }

// `commit -a` of a big mesh, killed at several moments: each time the repository holds
// either the old commit with the change still unstaged, or the new commit and a clean
// status; afterwards the repository keeps working.
TEST(CrashSafetyTest, KillDuringBigCommitLeavesBeforeOrAfter) {
  CliHarness h;
  h.init();
  h.copy_shared(kSmall, "big.obj");
  h.write("notes.txt", "notes\n");
  ASSERT_EQ(h.run({"add", "."}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "small"}).exit, 0);
  const std::string small_bytes = h.read("big.obj");
  const std::string big_bytes = read_whole_file(shared_data(kBig));

  int interrupted = 0;
  for (int delay : {20, 100, 300}) {
    SCOPED_TRACE("killed after " + std::to_string(delay) + " ms");
    // Start from a small version in HEAD each time.
    if (h.read("big.obj") != small_bytes) {
      h.write("big.obj", small_bytes);
      CliResult c = h.run({"commit", "-q", "-a", "-m", "small again"});
      ASSERT_EQ(c.exit, 0) << c.describe();
    }
    RepoState before = state_of(h);
    ASSERT_EQ(before.status.at("unstaged").size(), 0u);
    h.write("big.obj", big_bytes);
    const std::string message = "big " + std::to_string(delay);

    Child c = h.start({"commit", "-q", "-a", "-m", message});
    sleep_ms(delay);
    CliHarness::signal_child(c, SIGKILL);
    CliResult r = h.finish(c, 60);
    if (r.signal == SIGKILL) ++interrupted;
    else ASSERT_EQ(r.exit, 0) << r.describe();

    expect_fsck_clean(h);
    RepoState after = state_of(h);
    EXPECT_TRUE(h.read("big.obj") == big_bytes) << "commit must not touch the work file";
    if (after.ids == before.ids) {
      // Before: nothing committed, nothing staged, the change still in the work tree.
      EXPECT_EQ(after.status.at("head").get<std::string>(), before.ids.front());
      EXPECT_EQ(after.status.at("staged").size(), 0u) << "half state: staged " << paths_of(after.status.at("staged"));
      EXPECT_EQ(paths_of(after.status.at("unstaged")), "big.obj:modified ");
    } else {
      // After: exactly one new commit on top, with the message, and a clean status.
      ASSERT_EQ(after.ids.size(), before.ids.size() + 1) << "the log changed in an unexpected way";
      EXPECT_TRUE(std::equal(before.ids.begin(), before.ids.end(), after.ids.begin() + 1));
      Json top = h.log_json({"-n", "1"});
      EXPECT_EQ(top.at(0).at("message").get<std::string>(), message + "\n");
      EXPECT_EQ(after.status.at("head").get<std::string>(), after.ids.front());
      EXPECT_EQ(after.status.at("staged").size(), 0u) << paths_of(after.status.at("staged"));
      EXPECT_EQ(after.status.at("unstaged").size(), 0u) << paths_of(after.status.at("unstaged"));
    }
    // The repository is not left locked: the same commit can be made (or is done).
    CliOptions patient;
    patient.timeout_seconds = 60;
    CliResult again = h.run({"commit", "-q", "-a", "-m", message}, patient);
    EXPECT_FALSE(again.timed_out) << "the repository stayed locked after the kill";
    EXPECT_EQ(again.exit, after.ids == before.ids ? 0 : kExitNo) << again.describe();
    std::string why;
    EXPECT_TRUE(h.status_clean(&why)) << why;
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(interrupted, 0) << "no kill landed while the commit ran; the test proved nothing";
  // Every committed version is intact (fsck rebuilds each from its deltas).
  expect_fsck_clean(h);
  // The last big version checks out as the original file (to mvcs: copying the original
  // over it is no change).
  ASSERT_EQ(h.run({"commit", "-q", "--allow-empty", "-m", "end"}).exit, 0);
  std::string last_big;
  Json log = h.log_json();
  for (const auto& c : log)
    if (c.at("message").get<std::string>().rfind("big", 0) == 0) {
      last_big = c.at("id").get<std::string>();
      break;
    }
  ASSERT_FALSE(last_big.empty());
  h.remove("big.obj");
  ASSERT_EQ(h.run({"checkout", last_big, "--", "big.obj"}).exit, 0);
  h.write("big.obj", big_bytes);
  EXPECT_EQ(h.status_json().at("unstaged").size(), 0u);
}

// `add BIG` then `commit`, each killed at several moments.
TEST(CrashSafetyTest, KillDuringBigAddThenCommit) {
  CliHarness h;
  h.init();
  h.write("notes.txt", "notes\n");
  ASSERT_EQ(h.run({"add", "notes.txt"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "notes"}).exit, 0);
  const std::string big_bytes = read_whole_file(shared_data(kBig));
  int round = 0;
  for (int delay : {20, 100, 300}) {
    SCOPED_TRACE("killed after " + std::to_string(delay) + " ms");
    std::string name = "big" + std::to_string(round++) + ".obj";
    h.write(name, big_bytes);
    RepoState before = state_of(h);

    Child add = h.start({"add", name});
    sleep_ms(delay);
    CliHarness::signal_child(add, SIGKILL);
    CliResult ar = h.finish(add, 60);
    expect_fsck_clean(h);
    Json st = h.status_json();
    std::string staged = paths_of(st.at("staged"));
    EXPECT_TRUE(staged == "" || staged == name + ":added ") << "half state: " << staged;
    if (staged.empty()) {
      EXPECT_NE(ar.exit, 0) << "add reported success but staged nothing";
      ASSERT_EQ(st.at("untracked").size(), 1u);
      EXPECT_EQ(st.at("untracked").at(0).get<std::string>(), name);
      CliResult again = h.run({"add", name});
      ASSERT_EQ(again.exit, 0) << again.describe();
    }
    EXPECT_EQ(h.commit_ids(), before.ids);

    Child commit = h.start({"commit", "-q", "-m", "add " + name});
    sleep_ms(delay / 10);
    CliHarness::signal_child(commit, SIGKILL);
    CliResult cr = h.finish(commit, 60);
    expect_fsck_clean(h);
    RepoState after = state_of(h);
    if (after.ids == before.ids) {
      EXPECT_NE(cr.exit, 0);
      EXPECT_EQ(paths_of(after.status.at("staged")), name + ":added ") << "the staged file was lost";
      CliResult again = h.run({"commit", "-q", "-m", "add " + name});
      ASSERT_EQ(again.exit, 0) << again.describe();
    } else {
      ASSERT_EQ(after.ids.size(), before.ids.size() + 1);
      EXPECT_EQ(after.status.at("staged").size(), 0u) << paths_of(after.status.at("staged"));
    }
    std::string why;
    EXPECT_TRUE(h.status_clean(&why)) << why;
    h.remove(name);
    ASSERT_EQ(h.run({"restore", name}).exit, 0);
    EXPECT_TRUE(h.status_clean(&why)) << why;
    if (::testing::Test::HasFatalFailure()) return;
  }
  EXPECT_EQ(h.commit_ids().size(), 4u);
  expect_fsck_clean(h);
}

// gc rewrites and compacts the store: killed at any moment, no object may be lost.
TEST(CrashSafetyTest, KillDuringGcLosesNothing) {
  CliHarness h;
  h.init();
  auto versions = shared_files("histories/prusa-i3_x-carriage", {".stl"});
  ASSERT_EQ(versions.size(), 14u);
  for (size_t i = 0; i < versions.size(); ++i) {
    h.copy_in(versions[i], "part.stl");
    ASSERT_EQ(h.run({"add", "part.stl"}).exit, 0);
    ASSERT_EQ(h.run({"commit", "-q", "-m", "v" + std::to_string(i + 1)}).exit, 0);
  }
  // Some garbage for gc to drop: a branch with a commit, then deleted.
  ASSERT_EQ(h.run({"switch", "-q", "-c", "tmp"}).exit, 0);
  h.copy_shared("meshes/c3d_beetle.obj", "beetle.obj");
  ASSERT_EQ(h.run({"add", "beetle.obj"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "garbage"}).exit, 0);
  ASSERT_EQ(h.run({"switch", "-q", "main"}).exit, 0);
  ASSERT_EQ(h.run({"branch", "-q", "-D", "tmp"}).exit, 0);
  const std::vector<std::string> ids = h.commit_ids();

  // How long an uninterrupted gc takes on a copy of this store, to aim the kills.
  auto t0 = std::chrono::steady_clock::now();
  {
    CliHarness probe;
    fs::copy(h.path(".mvcs"), probe.path(".mvcs"), fs::copy_options::recursive);
    ASSERT_EQ(probe.run({"gc", "-q"}).exit, 0);
  }
  int full_ms = int(std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0).count());

  int interrupted = 0;
  for (double frac : {0.05, 0.3, 0.6, 0.9}) {
    int delay = std::max(1, int(full_ms * frac));
    SCOPED_TRACE("gc killed after " + std::to_string(delay) + " ms of ~" + std::to_string(full_ms));
    Child gc = h.start({"gc", "-q"});
    sleep_ms(delay);
    CliHarness::signal_child(gc, SIGKILL);
    CliResult r = h.finish(gc, 60);
    if (r.signal == SIGKILL) ++interrupted;
    else EXPECT_EQ(r.exit, 0) << r.describe();
    expect_fsck_clean(h);
    EXPECT_EQ(h.commit_ids(), ids) << "the history changed";
    std::string why;
    EXPECT_TRUE(h.status_clean(&why)) << why;
    if (::testing::Test::HasFatalFailure()) return;
  }
  // Every version is still there and checks out.
  for (size_t i = 0; i < versions.size(); ++i) {
    const std::string& id = ids[versions.size() - 1 - i];
    CliResult co = h.run({"checkout", id, "--", "part.stl"});
    ASSERT_EQ(co.exit, 0) << co.describe();
    h.copy_in(versions[i], "part.stl");
    EXPECT_EQ(h.status_json().at("unstaged").size(), 0u) << "version " << i + 1 << " changed after the killed gc";
  }
  CliResult gc = h.run({"gc", "-q"});
  EXPECT_EQ(gc.exit, 0) << gc.describe();
  expect_fsck_clean(h);
  RecordProperty("gc_kills_landed", interrupted);
}

// Two processes committing into one repository at the same moment: both succeed and
// both commits are in the log (none is lost by a lost update of the branch).
TEST(CrashSafetyTest, ConcurrentCommitsAreNotLost) {
  CliHarness h;
  h.init();
  ASSERT_EQ(h.run({"commit", "-q", "--allow-empty", "-m", "root"}).exit, 0);
  const int rounds = 10;
  for (int i = 0; i < rounds; ++i) {
    SCOPED_TRACE("round " + std::to_string(i));
    Child a = h.start({"commit", "-q", "--allow-empty", "-m", "A" + std::to_string(i)});
    Child b = h.start({"commit", "-q", "--allow-empty", "-m", "B" + std::to_string(i)});
    CliResult ra = h.finish(a, 60), rb = h.finish(b, 60);
    EXPECT_EQ(ra.exit, 0) << ra.describe();
    EXPECT_EQ(rb.exit, 0) << rb.describe();
  }
  Json log = h.log_json();
  ASSERT_TRUE(log.is_array());
  std::multiset<std::string> messages;
  for (const auto& c : log) messages.insert(c.at("message").get<std::string>());
  EXPECT_EQ(log.size(), size_t(1 + 2 * rounds)) << "commits were lost";
  for (int i = 0; i < rounds; ++i) {
    EXPECT_EQ(messages.count("A" + std::to_string(i) + "\n"), 1u) << "lost commit A" << i;
    EXPECT_EQ(messages.count("B" + std::to_string(i) + "\n"), 1u) << "lost commit B" << i;
  }
  // The history is one line: each commit's parent is the next one in the log.
  for (size_t i = 0; i + 1 < log.size(); ++i) {
    ASSERT_EQ(log.at(i).at("parents").size(), 1u);
    EXPECT_EQ(log.at(i).at("parents").at(0).get<std::string>(), log.at(i + 1).at("id").get<std::string>());
  }
  expect_fsck_clean(h);
}

// Two processes staging different files at once: the index keeps both.
TEST(CrashSafetyTest, ConcurrentAddsAreNotLost) {
  CliHarness h;
  h.init();
  ASSERT_EQ(h.run({"commit", "-q", "--allow-empty", "-m", "root"}).exit, 0);
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE("round " + std::to_string(i));
    std::string a = "a" + std::to_string(i) + ".obj", b = "b" + std::to_string(i) + ".off";
    h.copy_shared("meshes/c3d_spot.obj", a);
    h.copy_shared("meshes/c3d_homer.off", b);
    Child ca = h.start({"add", a});
    Child cb = h.start({"add", b});
    CliResult ra = h.finish(ca, 60), rb = h.finish(cb, 60);
    EXPECT_EQ(ra.exit, 0) << ra.describe();
    EXPECT_EQ(rb.exit, 0) << rb.describe();
    Json s = h.status_json();
    EXPECT_EQ(paths_of(s.at("staged")), a + ":added " + b + ":added ") << "a staged file was lost";
    EXPECT_EQ(s.at("untracked").size(), 0u);
    ASSERT_EQ(h.run({"commit", "-q", "-m", "round " + std::to_string(i)}).exit, 0);
  }
  expect_fsck_clean(h);
}

// Readers running while a big commit is written see the state before or after.
TEST(CrashSafetyTest, ReadersDuringACommitSeeBeforeOrAfter) {
  CliHarness h;
  h.init();
  h.copy_shared(kSmall, "big.obj");
  ASSERT_EQ(h.run({"add", "big.obj"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "small"}).exit, 0);
  const std::string old_head = h.commit_ids().front();
  h.copy_shared(kBig, "big.obj");
  Child writer = h.start({"commit", "-q", "-a", "-m", "big"});
  int reads = 0;
  for (int i = 0; i < 40; ++i) {
    CliResult log = h.run({"log", "--json", "-n", "1"});
    ASSERT_EQ(log.exit, 0) << log.describe();
    Json j = Json::parse(log.out);
    ASSERT_EQ(j.size(), 1u);
    const std::string msg = j.at(0).at("message").get<std::string>();
    EXPECT_TRUE(msg == "small\n" || msg == "big\n") << msg;
    CliResult fsck = h.run({"fsck", "-q"});
    EXPECT_EQ(fsck.exit, 0) << fsck.describe();
    ++reads;
    if (waitpid(writer.pid, &writer.status, WNOHANG) == writer.pid) {
      writer.reaped = true;
      break;
    }
  }
  CliResult w = h.finish(writer, 60);
  EXPECT_EQ(w.exit, 0) << w.describe();
  EXPECT_GT(reads, 0);
  EXPECT_NE(h.commit_ids().front(), old_head);
  expect_fsck_clean(h);
}

}  // namespace
}  // namespace mvcs::test
