// End-to-end stash on boxship snapshots: push sets staged and unstaged changes aside and
// leaves HEAD's files; list/apply/pop/drop; refusals leave everything as it was.
#include <gtest/gtest.h>

#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

class Stash : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    h.copy_in(boxship(10), "ship.obj");
    h.copy_in(boxship(40), "dock.obj");
    h.must({"add", "ship.obj", "dock.obj"});
    h.must({"commit", "-q", "-m", "base"});
  }
  void expect_mesh(const std::string& rel, int step) {
    CliResult eq = h.mesh_equal(boxship(step), h.path(rel), true);
    EXPECT_EQ(eq.exit, 0) << rel << " vs " << step << "\n" << eq.describe();
  }
  CliHarness h;
};

TEST_F(Stash, PushSetsChangesAsideAndPopBringsBackIndexAndWorkTree) {
  h.copy_in(boxship(100), "ship.obj");
  h.must({"add", "ship.obj"});          // staged
  h.copy_in(boxship(150), "ship.obj");     // and changed again, unstaged
  h.copy_in(boxship(90), "dock.obj");      // unstaged only
  h.write("new.txt", "new\n");
  h.must({"add", "new.txt"});           // a new staged file
  CliResult r = h.must({"stash"});
  EXPECT_TRUE(contains(r.out, "Saved working directory and index state WIP on main:")) << r.out;
  EXPECT_TRUE(h.status_clean());
  expect_mesh("ship.obj", 10);
  expect_mesh("dock.obj", 40);
  EXPECT_FALSE(h.exists("new.txt"));
  auto list = split_lines(h.must({"stash", "list"}).out);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_TRUE(contains(list[0], "stash@{0}: WIP on main: ")) << list[0];
  EXPECT_EQ(h.run({"fsck"}).exit, 0);

  h.must({"stash", "pop"});
  expect_mesh("ship.obj", 150);
  expect_mesh("dock.obj", 90);
  EXPECT_EQ(h.read("new.txt"), "new\n");
  Json s = h.status_json();
  // ship.obj staged (100) and modified (150); new.txt staged; dock.obj unstaged.
  EXPECT_EQ(s.at("staged").size(), 2u);
  EXPECT_EQ(s.at("unstaged").size(), 2u);
  EXPECT_EQ(h.must({"stash", "list"}).out, "");
  // The staged version is snapshot 100.
  h.must({"commit", "-q", "-m", "staged part"});
  h.remove("ship.obj");
  h.must({"checkout", "HEAD", "--", "ship.obj"});
  expect_mesh("ship.obj", 100);
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
}

TEST_F(Stash, SeveralEntriesListApplyAndDropByIndex) {
  h.copy_in(boxship(100), "ship.obj");
  h.must({"stash", "push", "-m", "first"});
  h.copy_in(boxship(200), "dock.obj");
  h.must({"stash", "push", "-m", "second"});
  auto list = split_lines(h.must({"stash", "list"}).out);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0], "stash@{0}: On main: second");
  EXPECT_EQ(list[1], "stash@{1}: On main: first");
  // apply keeps the entry.
  h.must({"stash", "apply", "stash@{1}"});
  expect_mesh("ship.obj", 100);
  EXPECT_EQ(split_lines(h.must({"stash", "list"}).out).size(), 2u);
  h.must({"reset", "-q", "--hard"});
  h.must({"stash", "drop", "1"});
  list = split_lines(h.must({"stash", "list"}).out);
  ASSERT_EQ(list.size(), 1u);
  EXPECT_EQ(list[0], "stash@{0}: On main: second");
  h.must({"stash", "pop"});
  expect_mesh("dock.obj", 200);
  // Nothing to stash, no such entry, bad entries.
  h.must({"reset", "-q", "--hard"});
  EXPECT_TRUE(contains(h.must({"stash"}).out, "No local changes to save"));
  EXPECT_EQ(h.run({"stash", "pop"}).exit, kExitError);
  EXPECT_EQ(h.run({"stash", "drop", "stash@{x}"}).exit, kExitError);
  EXPECT_EQ(h.run({"stash", "frobnicate"}).exit, kExitError);
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
}

TEST_F(Stash, PopRefusesOverLocalChangesAndKeepsTheEntry) {
  h.copy_in(boxship(100), "ship.obj");
  h.must({"stash"});
  h.copy_in(boxship(120), "ship.obj");  // a local change to the same path
  CliResult r = h.run({"stash", "pop"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "ship.obj (local changes)")) << r.err;
  expect_mesh("ship.obj", 120);
  EXPECT_EQ(split_lines(h.must({"stash", "list"}).out).size(), 1u);
  // HEAD changed the path since: also refused.
  h.must({"commit", "-q", "-a", "-m", "moved on"});
  r = h.run({"stash", "pop"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "changed in HEAD since the stash")) << r.err;
  EXPECT_TRUE(h.status_clean());
  // Back on the stash's base it applies.
  h.must({"reset", "-q", "--hard", "HEAD~1"});
  h.must({"stash", "pop"});
  expect_mesh("ship.obj", 100);
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
}

// Red team (issue 14, item 3): `stash` killed at one of its system calls (strace injects
// SIGKILL, or SIGINT as Ctrl-C would, at the Nth call) loses nothing: the change is still
// in the work tree, or it is in the stash and comes back from it. The work tree used to be
// reset before the stash committed, so a kill at the commit's first write lost the change.
TEST_F(Stash, KilledAtAnyStepLosesNoChange) {
  h.copy_in(boxship(150), "ship.obj");
  h.write("notes.txt", "edited notes\n");
  h.must({"add", "notes.txt"});
  h.must({"commit", "-q", "-m", "notes"});
  h.write("notes.txt", "uncommitted notes\n");
  CliResult base = h.must({"log", "--oneline"});
  struct Point {
    const char* syscall;
    int when;
    const char* signal;
  };
  int stashed = 0, untouched = 0;
  // The stash's commit (page writes, a sync, the meta page), then the work files (each
  // written, synced and renamed), then the index's commit.
  for (Point p : std::vector<Point>{{"pwrite64", 1, "INT"}, {"pwrite64", 1, "KILL"}, {"pwrite64", 3, "KILL"},
                                    {"rename", 1, "KILL"}, {"rename", 2, "KILL"}, {"fdatasync", 2, "KILL"}}) {
    std::string inject = std::string("inject=") + p.syscall + ":signal=" + p.signal + ":when=" + std::to_string(p.when);
    SCOPED_TRACE(inject);
    CliResult killed = h.run_program({"/usr/bin/strace", "-f", "-qq", "-o", "/dev/null", "-e", inject, MVCS_BINARY, "stash"});
    EXPECT_NE(killed.exit, 0) << "the injection point was never reached: " << killed.describe();
    CliResult f = h.run({"fsck", "-q"});
    EXPECT_EQ(f.exit, 0) << f.describe();
    if (h.read("notes.txt") == "uncommitted notes\n" && h.mesh_equal(boxship(150), h.path("ship.obj")).exit == 0) {
      ++untouched;
      if (h.must({"stash", "list"}).out.empty()) continue;
      h.must({"stash", "drop"});  // saved and still here: keep one copy for the next round
      continue;
    }
    // The work tree was (partly) reset: the stash must hold both changes.
    ++stashed;
    ASSERT_EQ(split_lines(h.must({"stash", "list"}).out).size(), 1u) << "the changes are in neither place";
    h.must({"reset", "-q", "--hard"});
    h.must({"stash", "pop"});
    expect_mesh("ship.obj", 150);
    EXPECT_EQ(h.read("notes.txt"), "uncommitted notes\n");
  }
  EXPECT_EQ(h.must({"log", "--oneline"}).out, base.out);
  EXPECT_GT(stashed, 0) << "no kill came after the stash was saved";
  EXPECT_GT(untouched, 0);
}

}  // namespace
}  // namespace mvcs::test
