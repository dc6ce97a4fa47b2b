// End-to-end: branch -v/-m, tag -l, show TAG, stash show/pop/apply, merge -n and push
// without an upstream, next to git doing the same (git on a text file, mvcs on a mesh).
#include <gtest/gtest.h>

#include "tests/commands/GitTwin.h"

namespace mvcs::test {
namespace {

class GitRefs : public ::testing::Test {
 protected:
  void SetUp() override {
    t.commit(0, "first");
    t.commit(1, "second");
  }
  GitTwin t;
};

TEST_F(GitRefs, BranchVerboseAndRename) {
  t.in_both({"branch", "feature-long-name", "HEAD~1"});
  t.expect_same({"branch", "-v"});
  t.expect_same({"branch", "--verbose"});
  t.in_both({"branch", "-m", "feature-long-name", "feat"});
  t.expect_same({"branch"});
  t.in_both({"branch", "-m", "trunk"});  // the current branch
  t.expect_same({"branch", "-v"});
  t.expect_same({"log", "-1", "--format=%d", "--decorate"});
  // Over an existing branch: refused, unless -M.
  auto [g, m] = t.both({"branch", "-m", "feat", "trunk"});
  EXPECT_EQ(g.exit, 128);
  EXPECT_EQ(m.exit, kExitError) << m.describe();
  EXPECT_TRUE(contains(m.err, "already exists")) << m.err;
  auto [g2, m2] = t.both({"branch", "-m", "nosuch", "x"});
  EXPECT_NE(g2.exit, 0);
  EXPECT_EQ(m2.exit, kExitError);
  // Not over the current branch, even with -M.
  auto [g3, m3] = t.both({"branch", "-M", "feat", "trunk"});
  EXPECT_EQ(g3.exit, 128);
  EXPECT_EQ(m3.exit, kExitError) << m3.describe();
  t.in_both({"branch", "other"});
  t.in_both({"branch", "-M", "feat", "other"});
  t.expect_same({"branch", "-v"});
}

TEST_F(GitRefs, TagListPatternAndShowAnnotated) {
  t.in_both({"tag", "v1.0", "HEAD~1"});
  t.in_both({"tag", "v1.1"});
  t.in_both({"tag", "beta"});
  t.expect_same({"tag", "-l"});
  t.expect_same({"tag", "-l", "v1.*"});
  t.expect_same({"tag", "--list", "b*"});
  t.expect_same({"tag", "-l", "nothing*"});
  // An annotated tag: git's header, the tagger and the message, then the commit.
  CliResult g = t.git({"tag", "-a", "-m", "Release one", "r1"}, {}, 1700000600);
  ASSERT_EQ(g.exit, 0) << g.describe();
  CliResult m = t.mvcs({"tag", "-m", "Release one", "r1"}, {}, 1700000600);
  ASSERT_EQ(m.exit, 0) << m.describe();
  g = t.git({"show", "r1", "--format=medium", "--decorate"});
  m = t.mvcs({"show", "r1"});
  ASSERT_EQ(m.exit, 0) << m.describe();
  auto gl = split_lines(g.out), ml = split_lines(m.out);
  ASSERT_GE(ml.size(), 11u) << m.out;
  for (size_t i = 0; i < 11; ++i) EXPECT_EQ(shape(ml[i]), shape(gl[i])) << i << "\n" << g.out << "\n----\n" << m.out;
  EXPECT_EQ(ml[1], std::string("Tagger: ") + kAuthorName + " <" + kAuthorEmail + ">");
  // A lightweight tag shows just its commit.
  EXPECT_EQ(t.mvcs({"show", "v1.1"}).out.rfind("commit ", 0), 0u);
}

TEST_F(GitRefs, StashShowAndPopPrintsStatus) {
  t.write_version(4);
  ASSERT_EQ(t.git({"stash", "-q"}).exit, 0);
  ASSERT_EQ(t.mvcs({"stash", "-q"}).exit, 0);
  auto [g, m] = t.both({"stash", "show"});
  ASSERT_EQ(m.exit, 0) << m.describe();
  EXPECT_EQ(g.exit, 0);
  auto gl = split_lines(g.out), ml = split_lines(m.out);
  ASSERT_EQ(ml.size(), gl.size()) << g.out << "\n----\n" << m.out;
  EXPECT_EQ(shape(ml[0].substr(0, ml[0].find('|'))), shape(gl[0].substr(0, gl[0].find('|'))));
  EXPECT_EQ(ml[1].substr(0, 15), gl[1].substr(0, 15));
  CliResult p = t.mvcs({"stash", "show", "-p"});
  EXPECT_EQ(p.exit, 0) << p.describe();
  EXPECT_TRUE(contains(p.out, "diff --mvcs a/shape.obj b/shape.obj\nshape.obj: +0 faces, -0 faces, 2 vertices moved")) << p.out;
  EXPECT_EQ(t.mvcs({"stash", "show", "stash@{3}"}).exit, kExitError);
  // apply, then pop: each prints the status it leaves, as git does; pop then drops it.
  for (const std::string action : {"apply", "pop"}) {
    SCOPED_TRACE(action);
    if (action == "pop") t.in_both({"checkout", "--", "."});
    auto [g, m] = t.both({"stash", action});
    EXPECT_EQ(g.exit, 0) << g.describe();
    ASSERT_EQ(m.exit, 0) << m.describe();
    EXPECT_TRUE(contains(g.out, "On branch main\n") && contains(g.out, "modified:   shape.txt\n")) << g.out;
    EXPECT_TRUE(contains(m.out, "On branch main\n") && contains(m.out, "modified:   shape.obj")) << m.out;
    EXPECT_EQ(contains(g.out, "Dropped"), action == "pop") << g.out;
    EXPECT_EQ(contains(m.out, "Dropped stash@{0}"), action == "pop") << m.out;
  }
}

TEST_F(GitRefs, MergeDashNMeansNoStat) {
  t.in_both({"branch", "topic"});
  t.in_both({"switch", "-q", "topic"});
  t.commit(2, "third");
  t.in_both({"switch", "-q", "main"});
  auto [g, m] = t.both({"merge", "-n", "topic"});
  ASSERT_EQ(m.exit, 0) << m.describe();
  EXPECT_EQ(g.exit, 0);
  EXPECT_EQ(split_lines(m.out).size(), split_lines(g.out).size()) << g.out << "\n----\n" << m.out;
  EXPECT_FALSE(contains(m.out, "file changed")) << m.out;
  EXPECT_FALSE(contains(g.out, "file changed")) << g.out;
  t.in_both({"reset", "-q", "--hard", "HEAD~1"});
  auto [g2, m2] = t.both({"merge", "topic"});
  EXPECT_TRUE(contains(m2.out, "1 file changed")) << m2.out;
  EXPECT_TRUE(contains(g2.out, "1 file changed")) << g2.out;
}

TEST_F(GitRefs, PushWithoutUpstreamRefusesAsSimple) {
  CliResult g = t.g.run_program({kGit, "clone", "-q", t.g.work().string(), t.g.root().string() + "/clone"});
  ASSERT_EQ(g.exit, 0) << g.describe();
  CliResult m = t.m.run({"clone", "-q", t.m.work().string(), "../clone"});
  ASSERT_EQ(m.exit, 0) << m.describe();
  const std::string gclone = t.g.root().string() + "/clone";
  CliOptions in_clone;
  in_clone.cwd = "../clone";
  ASSERT_EQ(t.git({"-C", gclone, "switch", "-q", "-c", "feat"}).exit, 0);
  ASSERT_EQ(t.mvcs({"switch", "-q", "-c", "feat"}, in_clone).exit, 0);
  for (const auto& args : std::vector<std::vector<std::string>>{{"push"}, {"push", "origin"}}) {
    std::vector<std::string> git_args{"-C", gclone};
    git_args.insert(git_args.end(), args.begin(), args.end());
    g = t.git(git_args);
    m = t.mvcs(args, in_clone);
    EXPECT_EQ(g.exit, 128) << g.describe();
    EXPECT_EQ(m.exit, kExitError) << m.describe();
    EXPECT_TRUE(contains(g.err, "The current branch feat has no upstream branch.")) << g.err;
    EXPECT_TRUE(contains(m.err, "The current branch feat has no upstream branch.")) << m.err;
    EXPECT_TRUE(contains(g.err, "    git push --set-upstream origin feat\n")) << g.err;
    EXPECT_TRUE(contains(m.err, "    mvcs push --set-upstream origin feat\n")) << m.err;
  }
  // The origin has no feat yet; -u pushes it and sets the upstream; then a bare push works.
  EXPECT_EQ(t.mvcs({"branch"}).out, "* main\n");
  m = t.mvcs({"push", "-q", "-u", "origin", "feat"}, in_clone);
  ASSERT_EQ(m.exit, 0) << m.describe();
  EXPECT_EQ(t.mvcs({"push", "-q"}, in_clone).exit, 0);
  EXPECT_EQ(t.mvcs({"branch"}).out, "  feat\n* main\n");
}

}  // namespace
}  // namespace mvcs::test
