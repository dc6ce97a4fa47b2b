// Progress on stderr, beside git: `clone --progress` prints git's "Receiving objects:
// 100% (N/N), ... done." lines even when stderr is a file, and without --progress (or
// with --no-progress) a non-terminal stderr gets none, as from git. gc, import-sequence
// and summarize --images report theirs the same way.
#include <gtest/gtest.h>

#include <regex>

#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"
#include "tests/commands/GitSandbox.h"

namespace mvcs::test {
namespace {

// A line of git's form "WHAT:  45% (412/921)..." ending ", done." for `what`.
bool has_git_progress(const std::string& err, const std::string& what) {
  std::regex line(what + ": +[0-9]+% \\([0-9]+/[0-9]+\\)[^\\r\\n]*, done\\.");
  return std::regex_search(err, line);
}

TEST(ProgressCli, CloneShowsGitsProgressWhenAskedAndOnlyThen) {
  CliHarness h;
  GitSandbox git(h);
  h.init();
  for (int step : {10, 60, 120, 200}) {
    h.copy_in(boxship(step), "ship.obj");
    h.must({"add", "ship.obj"});
    h.must({"commit", "-q", "-m", "step " + std::to_string(step)});
    git.write("a.txt", "step " + std::to_string(step) + "\n");
    git.commit_all("step " + std::to_string(step));
  }
  CliOptions io;
  io.cwd = "../io";
  std::string git_url = "file://" + git.dir().string();
  CliResult g = git.run({"clone", "--progress", git_url, "g1"}, git.options("../io"));
  CliResult m = h.run({"clone", "--progress", h.work().string(), "m1"}, io);
  ASSERT_EQ(g.exit, 0) << g.describe();
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  EXPECT_TRUE(has_git_progress(g.err, "Receiving objects")) << g.err;
  EXPECT_TRUE(has_git_progress(m.err, "Receiving objects")) << m.err;
  // stderr is a file here: no progress unless asked, and none when refused.
  for (const char* flag : {"", "--no-progress"}) {
    std::vector<std::string> gargs{"clone", git_url, std::string("g2") + flag};
    std::vector<std::string> margs{"clone", h.work().string(), std::string("m2") + flag};
    if (*flag) gargs.insert(gargs.begin() + 1, flag), margs.insert(margs.begin() + 1, flag);
    CliResult gq = git.run(gargs, git.options("../io"));
    CliResult mq = h.run(margs, io);
    ASSERT_EQ(gq.exit, 0) << gq.describe();
    ASSERT_EQ(mq.exit, kExitOk) << mq.describe();
    EXPECT_FALSE(contains(gq.err, "Receiving objects")) << gq.err;
    EXPECT_FALSE(contains(mq.err, "Receiving objects")) << mq.err;
    EXPECT_FALSE(contains(mq.err, "%")) << mq.err;
  }
  CliResult both = h.run({"clone", "--progress", "--no-progress", h.work().string(), "m3"}, io);
  EXPECT_EQ(both.exit, kExitError) << "one or the other\n" << both.describe();
  // -q silences progress unless it is forced, as in git.
  CliResult quiet = h.run({"clone", "-q", "--progress", h.work().string(), "m4"}, io);
  EXPECT_TRUE(has_git_progress(quiet.err, "Receiving objects")) << quiet.err;
}

TEST(ProgressCli, LongLocalCommandsReportTheirs) {
  CliHarness h;
  h.init();
  CliResult imp = h.run({"import-sequence", "--progress", shared_data("workflows/boxship").string()});
  ASSERT_EQ(imp.exit, kExitOk) << imp.describe();
  EXPECT_TRUE(has_git_progress(imp.err, "Reading snapshots")) << imp.err;
  EXPECT_TRUE(has_git_progress(imp.err, "Committing steps")) << imp.err;
  CliResult gc = h.run({"gc", "--progress"});
  ASSERT_EQ(gc.exit, kExitOk) << gc.describe();
  EXPECT_TRUE(has_git_progress(gc.err, "Compressing objects")) << gc.err;
  CliResult sum = h.run({"summarize", "boxship.obj", "--steps", "4", "--images", "../io/shots", "--progress"});
  ASSERT_EQ(sum.exit, kExitOk) << sum.describe();
  EXPECT_TRUE(has_git_progress(sum.err, "Drawing steps")) << sum.err;
  CliResult diff = h.run({"diff", "--progress", "HEAD~100", "HEAD"});
  EXPECT_EQ(diff.exit, kExitNo) << diff.describe();
  EXPECT_TRUE(has_git_progress(diff.err, "Matching meshes")) << diff.err;
  for (const char* a : {"artist0", "artist1"})
    h.must({"import-sequence", shared_data(std::string("workflows/scout-task/") + a).string(), "--path", "ship.obj",
            "--branch", a});
  CliResult cmp = h.run({"compare", "artist0", "artist1", "--path", "ship.obj", "--progress"});
  ASSERT_EQ(cmp.exit, kExitOk) << cmp.describe();
  for (const char* stage : {"Loading snapshots", "Matching snapshots", "Matching workflows", "Comparing snapshots"})
    EXPECT_TRUE(has_git_progress(cmp.err, stage)) << cmp.err;
  // Without --progress, stderr being a file: nothing but what the commands say.
  CliResult plain = h.run({"gc"});
  EXPECT_FALSE(contains(plain.err, "%")) << plain.err;
  CliResult plain_diff = h.run({"diff", "HEAD~100", "HEAD"});
  EXPECT_EQ(plain_diff.err, "") << plain_diff.describe();
  CliResult plain_cmp = h.run({"compare", "artist0", "artist1", "--path", "ship.obj", "--no-cache"});
  EXPECT_EQ(plain_cmp.err, "") << plain_cmp.describe();
}

}  // namespace
}  // namespace mvcs::test
