// End-to-end: `mvcs commit` without -m opens the editor as `git commit` does (git on a
// text file, mvcs on a mesh): the same commented template, the edited message committed,
// an empty one aborting with exit 1; the editor chosen as git chooses it.
#include <gtest/gtest.h>

#include "tests/commands/GitTwin.h"

namespace mvcs::test {
namespace {

class GitCommitEditor : public ::testing::Test {
 protected:
  void SetUp() override {
    t.commit(0, "first");
    t.write_version(2);
    ASSERT_EQ(t.git({"add", "shape.txt"}).exit, 0);
    ASSERT_EQ(t.mvcs({"add", "shape.obj"}).exit, 0);
    t.write_both("loose.txt", "x\n");
  }
  GitTwin t;
};

TEST_F(GitCommitEditor, TemplateAndMessageAsGits) {
  CliOptions g, m;
  g.env = {{"GIT_EDITOR", GitTwin::editor_script(t.g, "ed", "Edited in the editor\\n\\n# a comment\\nbody line\\n")}};
  m.env = {{"MVCS_EDITOR", GitTwin::editor_script(t.m, "ed", "Edited in the editor\\n\\n# a comment\\nbody line\\n")}};
  CliResult gr = t.git({"commit", "-q"}, g), mr = t.mvcs({"commit", "-q"}, m);
  ASSERT_EQ(gr.exit, 0) << gr.describe();
  ASSERT_EQ(mr.exit, 0) << mr.describe();
  // The template: the same lines, the mesh's name for the text file's.
  const std::string gs = GitTwin::seen_by_editor(t.g, "ed"), ms = GitTwin::seen_by_editor(t.m, "ed");
  EXPECT_EQ(shape(ms), shape(gs)) << "git:\n" << gs << "\nmvcs:\n" << ms;
  // The message without its comment lines.
  auto [gl, ml] = t.both({"log", "-1", "--format=%B"});
  EXPECT_EQ(ml.out, gl.out);
  EXPECT_EQ(ml.out, "Edited in the editor\n\nbody line\n\n");
}

TEST_F(GitCommitEditor, EmptyMessageAborts) {
  CliOptions g, m;
  g.env = {{"GIT_EDITOR", "true"}};
  m.env = {{"MVCS_EDITOR", "true"}};  // leaves the template: comments only
  CliResult gr = t.git({"commit"}, g), mr = t.mvcs({"commit"}, m);
  EXPECT_EQ(gr.exit, 1) << gr.describe();
  EXPECT_EQ(mr.exit, kExitNo) << mr.describe();
  EXPECT_TRUE(contains(gr.err, "Aborting commit due to empty commit message.")) << gr.err;
  EXPECT_TRUE(contains(mr.err, "Aborting commit due to empty commit message.")) << mr.err;
  EXPECT_EQ(t.m.commit_ids().size(), 1u);
  // An editor that fails: an error, and nothing committed.
  m.env = {{"MVCS_EDITOR", "false"}};
  mr = t.mvcs({"commit"}, m);
  EXPECT_EQ(mr.exit, kExitError) << mr.describe();
  EXPECT_TRUE(contains(mr.err, "problem with the editor 'false'")) << mr.err;
  EXPECT_EQ(t.m.commit_ids().size(), 1u);
  // Nothing staged: said before any editor opens.
  ASSERT_EQ(t.mvcs({"reset", "-q"}).exit, 0);
  mr = t.mvcs({"commit"}, m);
  EXPECT_EQ(mr.exit, kExitNo) << mr.describe();
  EXPECT_TRUE(contains(mr.out, "no changes added to commit")) << mr.out;
}

TEST_F(GitCommitEditor, EditorChosenAsGitChooses) {
  std::string a = GitTwin::editor_script(t.m, "a", "by a\\n"), b = GitTwin::editor_script(t.m, "b", "by b\\n"), c = GitTwin::editor_script(t.m, "c", "by c\\n"),
              d = GitTwin::editor_script(t.m, "d", "by d\\n");
  auto commit_with = [&](const std::vector<std::pair<std::string, std::string>>& env) {
    t.m.write("shape.obj", GitTwin::mesh_version(int(t.m.commit_ids().size()) + 3));
    EXPECT_EQ(t.mvcs({"add", "shape.obj"}).exit, 0);
    CliOptions o;
    o.env = env;
    CliResult r = t.mvcs({"commit", "-q"}, o);
    EXPECT_EQ(r.exit, 0) << r.describe();
    return t.mvcs({"log", "-1", "--format=%s"}).out;
  };
  ASSERT_EQ(t.mvcs({"config", "core.editor", b}).exit, 0);
  EXPECT_EQ(commit_with({{"MVCS_EDITOR", a}, {"VISUAL", c}, {"EDITOR", d}}), "by a\n");
  EXPECT_EQ(commit_with({{"VISUAL", c}, {"EDITOR", d}}), "by b\n");  // core.editor
  ASSERT_EQ(t.mvcs({"config", "--unset", "core.editor"}).exit, 0);
  EXPECT_EQ(commit_with({{"VISUAL", c}, {"EDITOR", d}}), "by c\n");
  EXPECT_EQ(commit_with({{"EDITOR", d}}), "by d\n");
}

}  // namespace
}  // namespace mvcs::test
