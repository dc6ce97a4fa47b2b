// `mvcs clean` end to end, beside `git clean` on the same tree: a tracked file, an
// untracked one, an ignored one and an untracked directory. Without -n or -f both
// refuse; -n lists what -f removes, -d adds directories, -x ignored files; tracked files
// are never touched.
#include <gtest/gtest.h>

#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"
#include "tests/commands/GitSandbox.h"

namespace mvcs::test {
namespace {

class CleanCli : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    h.copy_in(boxship(10), "ship.obj");
    h.write(".mvcsignore", "*.log\n");
    h.must({"add", "ship.obj", ".mvcsignore"});
    h.must({"commit", "-q", "-m", "one"});
    h.copy_in(boxship(20), "stray.obj");
    h.write("build.log", "log\n");
    h.copy_in(boxship(30), "scratch/try.obj");
    git.write("a.txt", "tracked\n");
    git.write(".gitignore", "*.log\n");
    git.commit_all("one");
    git.write("stray.txt", "stray\n");
    git.write("build.log", "log\n");
    git.write("scratch/try.txt", "try\n");
  }
  // git's output with its file names as mvcs's.
  static std::string as_mvcs(std::string out) {
    for (size_t at; (at = out.find(".txt")) != std::string::npos;) out.replace(at, 4, ".obj");
    return out;
  }
  void expect_same(const std::vector<std::string>& args) {
    CliResult g = git.run(args);
    CliResult m = h.run(args);
    EXPECT_EQ(g.exit, 0) << g.describe();
    EXPECT_EQ(m.exit, kExitOk) << m.describe();
    EXPECT_EQ(m.out, as_mvcs(g.out)) << "mvcs " << args.at(1);
  }

  CliHarness h;
  GitSandbox git{h};
};

TEST_F(CleanCli, DryRunsListWhatGitsList) {
  // Neither -n nor -f: both refuse and remove nothing.
  CliResult g = git.run({"clean"});
  CliResult m = h.run({"clean"});
  EXPECT_NE(g.exit, 0) << g.describe();
  EXPECT_EQ(m.exit, kExitError) << m.describe();
  EXPECT_EQ(m.err.rfind("mvcs: error: ", 0), 0u) << m.describe();
  EXPECT_TRUE(h.exists("stray.obj"));

  expect_same({"clean", "-n"});          // "Would remove stray.obj"
  expect_same({"clean", "-n", "-d"});    // and "Would remove scratch/"
  expect_same({"clean", "-n", "-x"});    // and build.log
  expect_same({"clean", "-n", "-d", "-x"});
  expect_same({"clean", "-n", "--", "scratch"});
  EXPECT_EQ(h.run({"clean", "-n"}).out, "Would remove stray.obj\n");
  EXPECT_TRUE(h.exists("stray.obj") && h.exists("build.log") && h.exists("scratch/try.obj")) << "-n removes nothing";
}

TEST_F(CleanCli, ForceRemovesAndKeepsTrackedFiles) {
  expect_same({"clean", "-f"});
  EXPECT_FALSE(h.exists("stray.obj"));
  EXPECT_TRUE(h.exists("build.log") && h.exists("scratch/try.obj"));
  expect_same({"clean", "-f", "-d", "-x"});
  EXPECT_FALSE(h.exists("build.log") || h.exists("scratch"));
  EXPECT_TRUE(h.exists("ship.obj") && h.exists(".mvcsignore"));
  EXPECT_TRUE(h.status_clean());
  EXPECT_EQ(git.must({"status", "--porcelain", "--ignored"}).out, "");
  // From a subdirectory, paths print relative to it, as git prints them.
  h.copy_in(boxship(40), "parts/left.obj");
  h.copy_in(boxship(50), "parts/sub/right.obj");
  h.must({"add", "parts/left.obj"});
  h.copy_in(boxship(60), "stray2.obj");
  git.write("parts/left.txt", "left\n");
  git.write("parts/sub/right.txt", "right\n");
  git.must({"add", "parts/left.txt"});
  git.write("stray2.txt", "stray\n");
  CliOptions in_parts;
  in_parts.cwd = "parts";
  CliResult sub = h.run({"clean", "-n", "-d", "--", ".."}, in_parts);
  CliResult gsub = git.run({"clean", "-n", "-d", "--", ".."}, git.options("parts"));
  EXPECT_EQ(sub.exit, kExitOk) << sub.describe();
  EXPECT_TRUE(contains(sub.out, "Would remove ../stray2.obj\n")) << sub.describe();
  EXPECT_TRUE(contains(sub.out, "Would remove sub/\n")) << sub.describe();
  EXPECT_EQ(sub.out, as_mvcs(gsub.out)) << gsub.describe();
}

}  // namespace
}  // namespace mvcs::test
