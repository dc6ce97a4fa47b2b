// End to end: how errors read, side by side with git. One prefix ("mvcs: error:", where
// git says "fatal:" or "error:") for every failure of every command, a remote's error
// printed once over ssh, a picture name that promises another format refused, and lint
// on files outside any repository.
#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"
#include "tests/commands/GitSandbox.h"

namespace mvcs::test {
namespace {

size_t count_of(const std::string& hay, const std::string& needle) {
  size_t n = 0;
  for (size_t at = hay.find(needle); at != std::string::npos; at = hay.find(needle, at + 1)) ++n;
  return n;
}

// mvcs fails as git does: non-zero, nothing on stdout, one prefixed message on stderr.
void expect_same_failure_shape(const CliResult& git, const CliResult& mvcs) {
  EXPECT_NE(git.exit, 0) << git.describe();
  EXPECT_TRUE(git.err.rfind("fatal: ", 0) == 0 || git.err.rfind("error: ", 0) == 0 || git.err.rfind("git: ", 0) == 0)
      << git.describe();
  EXPECT_EQ(mvcs.exit, kExitError) << mvcs.describe();
  EXPECT_EQ(mvcs.out, "") << mvcs.describe();
  EXPECT_EQ(mvcs.err.rfind("mvcs: error: ", 0), 0u) << mvcs.describe();
  EXPECT_EQ(count_of(mvcs.err, "mvcs: error: "), 1u) << mvcs.describe();
  EXPECT_FALSE(contains(mvcs.err, "fatal")) << mvcs.describe();
}

TEST(ErrorOutput, OnePrefixForEveryErrorAsGitHasOne) {
  CliHarness h;
  GitSandbox git(h);
  // Outside a repository (the harness's work tree is not one until init).
  CliOptions outside;
  outside.cwd = "../io";
  expect_same_failure_shape(h.run_program({"/usr/bin/git", "status"}, outside), h.run({"status"}, outside));

  h.init();
  h.copy_in(boxship(10), "ship.obj");
  git.write("a.txt", "one\n");
  // An unknown option, then the usage hint.
  CliResult g = git.run({"log", "--no-such-option"});
  CliResult m = h.run({"log", "--no-such-option"});
  expect_same_failure_shape(g, m);
  EXPECT_TRUE(contains(m.err, "Run 'mvcs log --help' for usage.")) << m.describe();
  // An unknown command.
  expect_same_failure_shape(git.run({"no-such-command"}), h.run({"no-such-command"}));
  // merge-file with a missing input (it said "mvcs: fatal:" before).
  expect_same_failure_shape(git.run({"merge-file", "a.txt", "missing.txt", "a.txt"}),
                            h.run({"merge-file", "ship.obj", "missing.obj", "ship.obj", "-o", "../io/out.obj"}));
  // A revision that does not exist.
  expect_same_failure_shape(git.run({"show", "no-such-rev"}), h.run({"show", "no-such-rev"}));
  // A mesh that does not parse (git has no such check: the shape alone).
  h.write("broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
  CliResult broken = h.run({"add", "broken.obj"});
  EXPECT_EQ(broken.exit, kExitError) << broken.describe();
  EXPECT_EQ(broken.err.rfind("mvcs: error: ", 0), 0u) << broken.describe();
}

TEST(ErrorOutput, ARemoteErrorIsPrintedOnceOverSsh) {
  CliHarness h;
  GitSandbox git(h);
  // Runs the remote command here; ssh passes the remote's stderr through, as this does.
  fs::path ssh = h.root() / "bin" / "fake-ssh";
  write_whole_file(ssh, "#!/bin/sh\nif [ \"$1\" = -p ]; then shift 2; fi\nshift\nexec /bin/sh -c \"$1\"\n");
  fs::permissions(ssh, fs::perms::owner_all);
  std::string missing = (h.root() / "no-such-repo").string();
  CliOptions mo;
  mo.cwd = "../io";
  mo.env = {{"PATH", fs::path(MVCS_BINARY).parent_path().string() + ":/usr/bin:/bin"}, {"MVCS_SSH", ssh.string()}};
  CliResult m = h.run({"clone", "localhost:" + missing, "copy"}, mo);
  CliResult g = git.run({"clone", "localhost:" + missing, "copy"},
                        git.options("", {{"GIT_SSH_COMMAND", ssh.string()}, {"GIT_SSH_VARIANT", "simple"}}));
  EXPECT_NE(g.exit, 0) << g.describe();
  EXPECT_EQ(count_of(g.err, missing), 1u) << "git says it once:\n" << g.describe();
  EXPECT_EQ(m.exit, kExitError) << m.describe();
  EXPECT_EQ(count_of(m.err, missing), 1u) << "the server's message, once:\n" << m.describe();
  EXPECT_EQ(count_of(m.err, "mvcs: error: "), 1u) << m.describe();
  EXPECT_FALSE(fs::exists(h.io() / "copy")) << "a failed clone leaves no directory";
}

TEST(ErrorOutput, PicturesArePngAndANameThatSaysOtherwiseIsRefused) {
  CliHarness h;
  h.copy_shared("meshes/igl_cube.off", "cube.off");
  for (const std::string name : {"cube.jpg", "cube.JPEG", "cube"}) {
    CliResult r = h.run({"render", "cube.off", "-o", "../io/" + name});
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, "mvcs: error: cannot write '../io/" + name + "': pictures are PNG only")) << r.describe();
    EXPECT_FALSE(fs::exists(h.io() / name)) << name;
  }
  CliResult ok = h.run({"render", "cube.off", "-o", "../io/cube.PNG", "--size", "64x48"});
  EXPECT_EQ(ok.exit, kExitOk) << ok.describe();
  EXPECT_EQ(read_whole_file(h.io() / "cube.PNG").substr(1, 3), "PNG");
}

TEST(ErrorOutput, LintChecksFilesOutsideAnyRepository) {
  CliHarness h;  // no repository: a team on git runs lint in its own hooks
  h.copy_shared("meshes/igl_cube.off", "scans/cube.off");
  h.copy_in(boxship(10), "ship.obj");
  CliResult good = h.run({"lint", "ship.obj", "scans"});
  EXPECT_EQ(good.exit, kExitOk) << good.describe();
  EXPECT_TRUE(contains(good.out, "ship.obj")) << good.describe();
  EXPECT_TRUE(contains(good.out, "scans/cube.off")) << "a directory's meshes, named as typed:\n" << good.describe();
  h.write("nan.obj", "v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n");
  CliResult nan = h.run({"lint", "nan.obj"});
  EXPECT_EQ(nan.exit, kExitNo) << nan.describe();
  EXPECT_TRUE(contains(nan.out, "nan.obj")) << nan.describe();
  h.write("bowtie.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n");
  EXPECT_EQ(h.run({"lint", "bowtie.obj"}).exit, kExitOk);
  EXPECT_EQ(h.run({"lint", "--strict", "bowtie.obj"}).exit, kExitNo);
  CliResult missing = h.run({"lint", "nope.obj"});
  EXPECT_EQ(missing.exit, kExitError) << missing.describe();
  EXPECT_TRUE(contains(missing.err, "mvcs: error: 'nope.obj' does not exist")) << missing.describe();
  // With no file named, lint still needs a repository (every tracked mesh).
  CliResult none = h.run({"lint"});
  EXPECT_EQ(none.exit, kExitError) << none.describe();
  EXPECT_TRUE(contains(none.err, "not an mvcs repository")) << none.describe();
}

}  // namespace
}  // namespace mvcs::test
