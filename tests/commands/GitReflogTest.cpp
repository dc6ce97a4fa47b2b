// End-to-end: `reflog`, `HEAD@{N}` revisions, `commit --amend` in the editor, and gc
// keeping what a reflog names, next to git doing the same (git on a text file, mvcs on a
// mesh): the same lines after shape(), the same exit codes.
#include <gtest/gtest.h>

#include "tests/commands/GitTwin.h"

namespace mvcs::test {
namespace {

class GitReflog : public ::testing::Test {
 protected:
  void SetUp() override {
    t.commit(0, "first");
    t.commit(1, "second");
    t.commit(2, "third");
  }
  std::string head_subject(bool git) {
    std::vector<std::string> args{"log", "-1", "--format=%s"};
    return git ? t.git(args).out : t.mvcs(args).out;
  }
  GitTwin t;
};

TEST_F(GitReflog, ABadResetIsUndoneWithHeadAtOne) {
  t.expect_same({"reflog"});
  t.in_both({"reset", "-q", "--hard", "HEAD~2"});
  t.expect_same({"reflog"});
  t.expect_same({"reflog", "show", "-n", "2"});
  t.expect_same({"reflog", "-2"});
  t.expect_same({"reflog", "main"});
  EXPECT_EQ(head_subject(false), "first\n");
  // HEAD@{1} is where HEAD was before the reset: resetting to it undoes the reset.
  auto [g, m] = t.both({"reset", "--hard", "HEAD@{1}"});
  ASSERT_EQ(g.exit, 0) << g.describe();
  ASSERT_EQ(m.exit, 0) << m.describe();
  EXPECT_EQ(shape(m.out), shape(g.out));
  EXPECT_EQ(head_subject(false), "third\n");
  EXPECT_EQ(t.m.read("shape.obj"), GitTwin::mesh_version(2));
  t.expect_same({"reflog"});
  // Composable with the ancestry suffixes.
  t.expect_same({"log", "--oneline", "HEAD@{2}~1"});
  t.expect_same({"log", "--oneline", "-1", "main@{2}^"});
}

TEST_F(GitReflog, ABadAmendIsUndoneWithHeadAtOne) {
  t.in_both({"commit", "-q", "--amend", "-m", "third, badly reworded"});
  t.expect_same({"reflog", "-n", "2"});
  t.in_both({"reset", "-q", "--soft", "HEAD@{1}"});
  EXPECT_EQ(head_subject(false), "third\n");
  EXPECT_EQ(head_subject(true), "third\n");
  t.expect_same({"reflog", "-n", "3"});
  t.expect_same({"status", "--short"});
}

TEST_F(GitReflog, OutOfRangeEntriesAndUnknownRefsAreErrors) {
  auto [g, m] = t.both({"log", "-1", "HEAD@{3}"});
  EXPECT_EQ(g.exit, 128);
  EXPECT_EQ(m.exit, kExitError) << m.describe();
  EXPECT_TRUE(contains(g.err, "log for 'HEAD' only has 3 entries")) << g.err;
  EXPECT_EQ(m.err, "mvcs: error: log for 'HEAD' only has 3 entries\n");
  auto [g2, m2] = t.both({"reflog", "show", "nosuch"});
  EXPECT_EQ(g2.exit, 128);
  EXPECT_EQ(m2.exit, kExitError) << m2.describe();
  EXPECT_TRUE(contains(m2.err, "unknown revision 'nosuch'")) << m2.err;
  // exists answers with the exit code.
  auto [g3, m3] = t.both({"reflog", "exists", "refs/heads/main"});
  EXPECT_EQ(g3.exit, 0);
  EXPECT_EQ(m3.exit, 0);
  auto [g4, m4] = t.both({"reflog", "exists", "main"});  // the full name, as git's
  EXPECT_EQ(g4.exit, 1);
  EXPECT_EQ(m4.exit, kExitNo);
}

TEST_F(GitReflog, ACommandThatFailsLeavesNoEntry) {
  const std::string before = t.mvcs({"reflog"}).out;
  auto [g, m] = t.both({"reset", "--hard", "nosuch"});
  EXPECT_EQ(g.exit, 128);
  EXPECT_EQ(m.exit, kExitError) << m.describe();
  // A commit a pre-commit hook refuses.
  t.write_version(4);
  ASSERT_EQ(t.mvcs({"add", "shape.obj"}).exit, 0);
  t.m.write(".mvcs/hooks/pre-commit", "#!/bin/sh\nexit 1\n");
  fs::permissions(t.m.path(".mvcs/hooks/pre-commit"), fs::perms::owner_all);
  CliResult refused = t.mvcs({"commit", "-m", "refused"});
  EXPECT_EQ(refused.exit, kExitNo) << refused.describe();
  // A switch that local changes are in the way of.
  ASSERT_EQ(t.mvcs({"branch", "old", "HEAD~2"}).exit, 0);
  CliResult blocked = t.mvcs({"switch", "old"});
  EXPECT_EQ(blocked.exit, kExitError) << blocked.describe();
  EXPECT_EQ(t.mvcs({"reflog"}).out, before);
}

TEST_F(GitReflog, DeleteDropsOneEntry) {
  t.in_both({"reset", "-q", "--hard", "HEAD~1"});
  t.in_both({"reflog", "delete", "HEAD@{1}"});
  t.expect_same({"reflog"});
  t.in_both({"reflog", "delete", "main@{0}", "main@{0}"});  // one after the other, as git
  t.expect_same({"reflog", "main"});
  auto [g, m] = t.both({"reflog", "delete", "HEAD"});
  EXPECT_NE(g.exit, 0);
  EXPECT_EQ(m.exit, kExitError) << m.describe();
  EXPECT_TRUE(contains(m.err, "not a reflog entry: 'HEAD'")) << m.err;
}

TEST_F(GitReflog, EveryRefMoveIsLogged) {
  t.in_both({"switch", "-q", "-c", "side"});
  t.commit(3, "fourth");
  t.in_both({"switch", "-q", "main"});
  t.in_both({"merge", "-q", "side"});                 // Fast-forward
  t.in_both({"reset", "-q", "--hard", "HEAD~1"});
  CliResult g = t.git({"cherry-pick", "side"}), m = t.mvcs({"cherry-pick", "side"});
  ASSERT_EQ(g.exit, 0) << g.describe();
  ASSERT_EQ(m.exit, 0) << m.describe();
  ASSERT_EQ(t.git({"revert", "--no-edit", "HEAD"}).exit, 0);
  ASSERT_EQ(t.mvcs({"revert", "HEAD"}).exit, 0);
  t.in_both({"checkout", "-q", "HEAD~1"});
  t.in_both({"checkout", "-q", "main"});
  t.expect_same({"reflog"});
  t.expect_same({"reflog", "side"});
  // A renamed branch keeps its log under the new name; a deleted one loses it.
  t.in_both({"branch", "-m", "side", "feature"});
  t.expect_same({"reflog", "feature"});
  auto [g2, m2] = t.both({"reflog", "exists", "refs/heads/side"});
  EXPECT_EQ(g2.exit, 1);
  EXPECT_EQ(m2.exit, kExitNo);
  t.in_both({"branch", "-q", "-D", "feature"});
  auto [g3, m3] = t.both({"reflog", "feature"});
  EXPECT_EQ(g3.exit, 128);
  EXPECT_EQ(m3.exit, kExitError) << m3.describe();
  // The stash resets as `reset --hard` does, and says so in HEAD's log.
  t.write_version(5);
  t.in_both({"stash", "-q"});
  t.expect_same({"reflog", "-n", "2"});
  // The json form: the same entries.
  CliResult j = t.mvcs({"reflog", "--json", "-n", "2"});
  ASSERT_EQ(j.exit, 0) << j.describe();
  Json entries = Json::parse(j.out);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].at("selector"), "HEAD@{0}");
  EXPECT_EQ(entries[0].at("message"), "reset: moving to HEAD");
  EXPECT_EQ(entries[0].at("who").at("name"), kAuthorName);
  EXPECT_EQ(entries[1].at("message"), "checkout: moving from " + entries[1].at("old").get<std::string>() + " to main");
}

TEST_F(GitReflog, AmendWithoutMessageOpensTheEditorOnTheOldMessage) {
  t.write_version(3);
  ASSERT_EQ(t.git({"add", "shape.txt"}).exit, 0);
  ASSERT_EQ(t.mvcs({"add", "shape.obj"}).exit, 0);
  CliOptions g, m;
  g.env = {{"GIT_EDITOR", GitTwin::editor_script(t.g, "ed", "third, reworded\\n")}};
  m.env = {{"MVCS_EDITOR", GitTwin::editor_script(t.m, "ed", "third, reworded\\n")}};
  CliResult gr = t.git({"commit", "-q", "--amend"}, g), mr = t.mvcs({"commit", "-q", "--amend"}, m);
  ASSERT_EQ(gr.exit, 0) << gr.describe();
  ASSERT_EQ(mr.exit, 0) << mr.describe();
  const std::string gs = GitTwin::seen_by_editor(t.g, "ed"), ms = GitTwin::seen_by_editor(t.m, "ed");
  EXPECT_EQ(shape(ms), shape(gs)) << "git:\n" << gs << "\nmvcs:\n" << ms;
  EXPECT_TRUE(contains(ms, "third\n\n# Please enter the commit message")) << ms;
  EXPECT_EQ(head_subject(false), "third, reworded\n");
  t.expect_same({"reflog", "-n", "1"});
  // An emptied message aborts with git's words and exit code; nothing moves.
  const std::string before = t.mvcs({"reflog"}).out;
  g.env = {{"GIT_EDITOR", GitTwin::editor_script(t.g, "ed", "# only a comment\\n")}};
  m.env = {{"MVCS_EDITOR", GitTwin::editor_script(t.m, "ed", "# only a comment\\n")}};
  gr = t.git({"commit", "--amend"}, g);
  mr = t.mvcs({"commit", "--amend"}, m);
  EXPECT_EQ(gr.exit, 1) << gr.describe();
  EXPECT_EQ(mr.exit, kExitNo) << mr.describe();
  EXPECT_TRUE(contains(gr.err, "Aborting commit due to empty commit message.")) << gr.err;
  EXPECT_EQ(mr.err, "Aborting commit due to empty commit message.\n");
  EXPECT_EQ(t.mvcs({"reflog"}).out, before);
  EXPECT_EQ(head_subject(false), "third, reworded\n");
  // --no-edit keeps the message without an editor.
  m.env = {{"MVCS_EDITOR", "false"}};
  mr = t.mvcs({"commit", "-q", "--amend", "--no-edit"}, m);
  EXPECT_EQ(mr.exit, 0) << mr.describe();
  EXPECT_EQ(head_subject(false), "third, reworded\n");
}

TEST_F(GitReflog, GcKeepsWhatReflogsNameUntilTheyExpire) {
  t.in_both({"reset", "-q", "--hard", "HEAD~2"});
  const std::string gone_g = t.git({"rev-parse", "HEAD@{1}"}).out.substr(0, 40);
  const std::string gone_m = t.mvcs({"log", "-1", "--format=%H", "HEAD@{1}"}).out.substr(0, 64);
  CliResult gc = t.mvcs({"gc", "-q"});
  ASSERT_EQ(gc.exit, 0) << gc.describe();
  EXPECT_EQ(t.mvcs({"fsck"}).exit, 0);
  EXPECT_EQ(t.mvcs({"show", gone_m}).exit, 0) << "gc dropped a commit the reflog names";
  // Expired, the entries go and gc drops the commits only they kept, as git's does.
  t.in_both({"reflog", "expire", "--expire=now", "--all"});
  auto [g, m] = t.both({"reflog"});
  EXPECT_EQ(m.out, g.out);
  EXPECT_EQ(m.out, "");
  ASSERT_EQ(t.git({"gc", "-q", "--prune=now"}).exit, 0);
  ASSERT_EQ(t.mvcs({"gc", "-q"}).exit, 0);
  EXPECT_NE(t.git({"cat-file", "-e", gone_g}).exit, 0);
  CliResult shown = t.mvcs({"show", gone_m});
  EXPECT_EQ(shown.exit, kExitError) << shown.describe();
  EXPECT_EQ(t.mvcs({"fsck"}).exit, 0);
  // New moves are logged again after the expiry.
  t.in_both({"commit", "-q", "--allow-empty", "-m", "after"});
  t.expect_same({"reflog"});
}

}  // namespace
}  // namespace mvcs::test
