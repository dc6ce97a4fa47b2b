// run_hook(): spawning without a shell, arguments as given, stdin, environment, status.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "vcs/repo/Hooks.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

class Hooks : public ::testing::Test {
 protected:
  void SetUp() override {
    work_ = fs::temp_directory_path() / ("mvcs-hooks-" + std::to_string(::getpid()) + "-" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(work_);
    fs::create_directories(work_);
    repo_.emplace(Repository::init(work_));
  }
  void TearDown() override {
    repo_.reset();
    fs::remove_all(work_);
  }
  void hook(const std::string& name, const std::string& script, bool executable = true) {
    fs::create_directories(repo_->dir() / "hooks");
    std::ofstream(repo_->dir() / "hooks" / name) << script;
    ::chmod((repo_->dir() / "hooks" / name).c_str(), executable ? 0755 : 0644);
  }
  std::string read(const std::string& rel) {
    std::ifstream in(work_ / rel);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  fs::path work_;
  std::optional<Repository> repo_;
};

TEST_F(Hooks, ArgumentsReachTheHookVerbatimWithStdinAndEnvironment) {
  hook("pre-push",
       "#!/bin/sh\n"
       "for a in \"$@\"; do printf '[%s]\\n' \"$a\"; done > args.txt\n"
       "cat > stdin.txt\n"
       "printf '%s\\n%s\\n%s\\n' \"$MVCS_DIR\" \"$MVCS_WORK_TREE\" \"$EXTRA\" > env.txt\n"
       "pwd > cwd.txt\n"
       "exit 3\n");
  HookRun run;
  run.args = {"origin", "two words", "$(touch pwned) `x` ; | *"};
  run.stdin_data = "refs/heads/main abc refs/heads/main def\n";
  run.env = {{"EXTRA", "yes"}};
  auto status = run_hook(*repo_, "pre-push", run);
  ASSERT_TRUE(status);
  EXPECT_EQ(*status, 3);
  EXPECT_EQ(read("args.txt"), "[origin]\n[two words]\n[$(touch pwned) `x` ; | *]\n");
  EXPECT_FALSE(fs::exists(work_ / "pwned"));
  EXPECT_EQ(read("stdin.txt"), run.stdin_data);
  EXPECT_EQ(read("env.txt"), repo_->dir().string() + "\n" + work_.string() + "\n" + "yes\n");
  EXPECT_EQ(fs::canonical(read("cwd.txt").substr(0, read("cwd.txt").size() - 1)), fs::canonical(work_));
}

TEST_F(Hooks, MissingOrNonExecutableHooksDoNotRun) {
  EXPECT_FALSE(run_hook(*repo_, "pre-commit"));
  hook("pre-commit", "#!/bin/sh\ntouch ran\n", false);
  EXPECT_FALSE(hook_present(*repo_, "pre-commit"));
  EXPECT_FALSE(run_hook(*repo_, "pre-commit"));
  EXPECT_FALSE(fs::exists(work_ / "ran"));
}

TEST_F(Hooks, AHookThatIgnoresStdinOrDiesIsReportedNotFatal) {
  hook("pre-push", "#!/bin/sh\nexit 0\n");
  HookRun run;
  run.stdin_data = std::string(1 << 20, 'x');  // more than a socket buffer, never read
  EXPECT_EQ(run_hook(*repo_, "pre-push", run), 0);
  hook("pre-commit", "#!/bin/sh\nkill -9 $$\n");
  EXPECT_EQ(run_hook(*repo_, "pre-commit"), 128 + 9);
}

}  // namespace
}  // namespace mvcs::vcs
