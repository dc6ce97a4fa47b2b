// End-to-end: `mvcs diff --stat/--name-only/--name-status` next to git's on the same
// changes (git on a text file, mvcs on a mesh); --image with several changed meshes; the
// git driver on a file that is no mesh.
#include <gtest/gtest.h>

#include "tests/commands/GitTwin.h"

namespace mvcs::test {
namespace {

class GitDiff : public ::testing::Test {
 protected:
  // Committed: shape v0, notes.txt, gone.txt. Then: shape v2 and notes.txt changed,
  // gone.txt deleted, new.txt added (staged).
  void SetUp() override {
    t.commit(0, "first");
    t.write_both("notes.txt", "kept\n");
    t.write_both("gone.txt", "going\n");
    for (bool git : {true, false}) {
      auto run = [&](const std::vector<std::string>& args) { return git ? t.git(args) : t.mvcs(args); };
      ASSERT_EQ(run({"add", "notes.txt", "gone.txt"}).exit, 0);
      ASSERT_EQ(run({"commit", "-q", "-m", "notes"}).exit, 0);
    }
    t.write_version(2);
    t.write_both("notes.txt", "kept, changed\n");
    t.write_both("new.txt", "new\n");
    ASSERT_EQ(t.git({"add", "new.txt"}).exit, 0);
    ASSERT_EQ(t.mvcs({"add", "new.txt"}).exit, 0);
    ASSERT_EQ(t.git({"rm", "-q", "gone.txt"}).exit, 0);
    ASSERT_EQ(t.mvcs({"rm", "-q", "gone.txt"}).exit, 0);
  }
  // mvcs diff's status always tells (1: differences), as git's does with --exit-code.
  void expect_same(const std::vector<std::string>& args) {
    std::vector<std::string> git_args = args;
    git_args.push_back("--exit-code");
    CliResult g = t.git(git_args), m = t.mvcs(args);
    EXPECT_EQ(m.exit, g.exit) << g.describe() << "\n" << m.describe();
    EXPECT_EQ(shape(m.out), shape(g.out)) << "git:\n" << g.out << "\nmvcs:\n" << m.out;
  }
  GitTwin t;
};

TEST_F(GitDiff, NamesAndStatusLetters) {
  expect_same({"diff", "--name-only"});
  expect_same({"diff", "--name-status"});
  expect_same({"diff", "--cached", "--name-only"});
  expect_same({"diff", "--cached", "--name-status"});
  expect_same({"diff", "HEAD", "--name-status"});
  expect_same({"diff", "HEAD~1", "HEAD", "--name-status"});
  expect_same({"diff", "HEAD~1..HEAD", "--name-only"});
  EXPECT_EQ(t.mvcs({"diff", "--name-status"}).out, "M\tnotes.txt\nM\tshape.obj\n");
  expect_same({"diff", "HEAD", "HEAD", "--name-only"});  // nothing, exit 0
}

TEST_F(GitDiff, StatHasGitsShape) {
  for (const auto& args : std::vector<std::vector<std::string>>{{"diff", "--stat"}, {"diff", "HEAD", "--stat"}}) {
    auto [g, m] = t.both(args);
    auto gl = split_lines(g.out), ml = split_lines(m.out);
    ASSERT_EQ(ml.size(), gl.size()) << g.out << "\n----\n" << m.out;
    for (size_t i = 0; i + 1 < gl.size(); ++i) {
      EXPECT_EQ(shape(ml[i].substr(0, ml[i].find('|'))), shape(gl[i].substr(0, gl[i].find('|')))) << i;
    }
    EXPECT_EQ(ml.back().substr(0, 16), gl.back().substr(0, 16)) << ml.back() << " / " << gl.back();
  }
  CliResult m = t.mvcs({"diff", "--stat"});
  EXPECT_TRUE(contains(m.out, " shape.obj | ")) << m.out;
  EXPECT_TRUE(contains(m.out, " notes.txt | Bin 5 -> 14 bytes")) << m.out;
  EXPECT_TRUE(contains(m.out, " shape.obj | 1 ~\n")) << m.out;  // one vertex moved
  EXPECT_TRUE(contains(m.out, " 2 files changed, 1 element moved or changed(~)\n")) << m.out;
}

TEST_F(GitDiff, ImageWithSeveralMeshes) {
  std::string cube = read_whole_file(shared_data("meshes/igl_cube.off"));
  t.m.write("cube.off", cube);
  ASSERT_EQ(t.mvcs({"add", "cube.off", "shape.obj"}).exit, 0);
  ASSERT_EQ(t.mvcs({"commit", "-q", "-m", "two meshes"}).exit, 0);
  cube.replace(cube.find(" 1.0   0.0   1.0"), 16, " 1.5   0.0   1.0");
  t.m.write("cube.off", cube);
  t.m.write("shape.obj", GitTwin::mesh_version(5));
  // One file: the first mesh drawn, and it says which.
  fs::path png = t.m.io() / "one.png";
  CliResult r = t.mvcs({"diff", "--image", png.string(), "--size", "200x150"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(fs::exists(png));
  EXPECT_TRUE(contains(r.err, "drew cube.off, the first of 2 changed meshes")) << r.err;
  // A directory: one picture per mesh.
  fs::create_directories(t.m.io() / "pics");
  r = t.mvcs({"diff", "--image", (t.m.io() / "pics").string() + "/", "--size", "200x150"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  for (const char* name : {"cube.off.png", "shape.obj.png"}) {
    fs::path p = t.m.io() / "pics" / name;
    ASSERT_TRUE(fs::exists(p)) << p;
    EXPECT_EQ(read_whole_file(p).substr(1, 3), "PNG");
  }
  EXPECT_TRUE(r.err.empty()) << r.err;
  // A directory that is not there is an error, and nothing is made.
  r = t.mvcs({"diff", "--image", (t.m.io() / "nope").string() + "/"});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_FALSE(fs::exists(t.m.io() / "nope"));
}

TEST_F(GitDiff, GitDriverOnAFileThatIsNoMesh) {
  // git's own repository, with mvcs as its external diff for every file.
  std::string driver = std::string(MVCS_BINARY) + " diff --git-driver";
  CliOptions o;
  o.env = {{"GIT_EXTERNAL_DIFF", driver}};
  CliResult plain = t.git({"diff", "HEAD", "--", "notes.txt"});
  CliResult with_driver = t.g.run_program({kGit, "-c", "diff.external=" + driver, "diff", "HEAD", "--", "notes.txt"}, o);
  EXPECT_EQ(with_driver.exit, 0) << with_driver.describe();
  EXPECT_EQ(plain.exit, 0);
  EXPECT_TRUE(contains(with_driver.out, "diff --git a/notes.txt b/notes.txt\nBinary files a/notes.txt and b/notes.txt differ\n"))
      << with_driver.describe();
  EXPECT_FALSE(contains(with_driver.err, "external diff died")) << with_driver.err;
  // An added file and a deleted one: /dev/null on its side, as git writes it.
  CliResult added = t.g.run_program({kGit, "diff", "--cached", "--", "new.txt", "gone.txt"}, o);
  EXPECT_EQ(added.exit, 0) << added.describe();
  EXPECT_TRUE(contains(added.out, "Binary files /dev/null and b/new.txt differ")) << added.out;
  EXPECT_TRUE(contains(added.out, "Binary files a/gone.txt and /dev/null differ")) << added.out;
}

}  // namespace
}  // namespace mvcs::test
