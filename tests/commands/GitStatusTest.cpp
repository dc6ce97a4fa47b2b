// End-to-end: `mvcs status -s/--porcelain[=v2]/-z/-b` next to git's on the same changes
// (git on a text file, mvcs on a mesh): the same lines, no face counts; and git's
// closing line when only untracked files are there.
#include <gtest/gtest.h>

#include "tests/commands/GitTwin.h"

namespace mvcs::test {
namespace {

class GitStatus : public ::testing::Test {
 protected:
  void SetUp() override {
    t.commit(0, "first");
    t.write_both("notes.txt", "kept\n");
    t.write_both("gone.txt", "going\n");
    for (auto* side : {"git", "mvcs"}) {
      auto run = [&](const std::vector<std::string>& args) {
        return std::string(side) == "git" ? t.git(args) : t.mvcs(args);
      };
      ASSERT_EQ(run({"add", "notes.txt", "gone.txt"}).exit, 0);
      ASSERT_EQ(run({"commit", "-q", "-m", "notes"}).exit, 0);
    }
  }
  // Staged: new.txt added, notes.txt modified; unstaged: shape.* modified, gone.txt
  // deleted; untracked: loose.txt, zz/inner.txt.
  void make_changes() {
    t.write_both("new.txt", "new\n");
    t.write_both("notes.txt", "kept, changed\n");
    ASSERT_EQ(t.git({"add", "new.txt", "notes.txt"}).exit, 0);
    ASSERT_EQ(t.mvcs({"add", "new.txt", "notes.txt"}).exit, 0);
    t.write_version(3);
    t.g.remove("gone.txt");
    t.m.remove("gone.txt");
    t.write_both("loose.txt", "x\n");
    t.write_both("zz/inner.txt", "y\n");
  }
  GitTwin t;
};

TEST_F(GitStatus, ShortAndPorcelainV1AreGitsLines) {
  make_changes();
  t.expect_same({"status", "-s"});
  t.expect_same({"status", "--short"});
  t.expect_same({"status", "--porcelain"});
  t.expect_same({"status", "--porcelain=v1"});
  t.expect_same({"status", "-s", "-b"});
  t.expect_same({"status", "--porcelain", "--branch"});
  CliResult m = t.mvcs({"status", "-s"});
  EXPECT_EQ(m.out, " D gone.txt\nA  new.txt\nM  notes.txt\n M shape.obj\n?? loose.txt\n?? zz/\n") << m.out;
}

TEST_F(GitStatus, NulTerminatedAndV2) {
  make_changes();
  t.write_both("a b.txt", "spaced\n");
  t.write_both("\xc3\xa9t\xc3\xa9.txt", "accented\n");
  t.expect_same({"status", "-s"});  // quoted as git quotes them
  t.expect_same({"status", "-z"});
  t.expect_same({"status", "--porcelain", "-z"});
  t.expect_same({"status", "--porcelain=v2"});
  t.expect_same({"status", "--porcelain=v2", "-z"});
  t.expect_same({"status", "--porcelain=v2", "--branch"});
  EXPECT_EQ(t.mvcs({"status", "-z"}).out.find('\n'), std::string::npos);
  auto [g, m] = t.both({"status", "--porcelain=v9"});
  EXPECT_EQ(g.exit, 128);
  EXPECT_EQ(m.exit, kExitError);
}

TEST_F(GitStatus, StagedRenameAndClean) {
  t.expect_same({"status", "-s"});  // clean: nothing at all
  ASSERT_EQ(t.git({"mv", "notes.txt", "moved.txt"}).exit, 0);
  ASSERT_EQ(t.mvcs({"mv", "notes.txt", "moved.txt"}).exit, 0);
  t.expect_same({"status", "-s"});
  t.expect_same({"status", "--porcelain", "-z"});
  CliResult m = t.mvcs({"status", "--porcelain=v2"});
  EXPECT_TRUE(contains(m.out, "2 R. N... 100644 100644 100644 ")) << m.out;
  EXPECT_TRUE(contains(m.out, " R100 moved.txt\tnotes.txt\n")) << m.out;
}

TEST_F(GitStatus, OnlyUntrackedFilesSayNothingAdded) {
  t.write_both("loose.txt", "x\n");
  auto [g, m] = t.both({"status"});
  EXPECT_EQ(m.exit, g.exit);
  auto last = [](const std::string& out) { return split_lines(out).back(); };
  EXPECT_EQ(last(g.out), "nothing added to commit but untracked files present (use \"git add\" to track)");
  EXPECT_EQ(last(m.out), "nothing added to commit but untracked files present (use \"mvcs add\" to track)");
}

}  // namespace
}  // namespace mvcs::test
