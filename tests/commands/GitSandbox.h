// A git repository beside a CliHarness's mvcs work tree, for tests that run one scenario
// through both tools and compare the shape of what they print and their exit codes
// (git on a text file, mvcs on a mesh).
//
//   mvcs::test::CliHarness h;
//   mvcs::test::GitSandbox git(h);           // <tmp>/git, `git init -q -b main` done
//   git.write("a.txt", "one\n");
//   git.must({"add", "a.txt"});
//   CliResult r = git.run({"status"});    // r.exit, r.out, r.err as for mvcs
//
// git runs with the harness's environment rules plus a config of its own (no system or
// global config, a fixed identity and dates) so its ids and messages are reproducible.
#pragma once

#include "tests/commands/CliHarness.h"

namespace mvcs::test {

class GitSandbox {
 public:
  explicit GitSandbox(CliHarness& h) : h_(h) {
    fs::create_directories(dir());
    CliResult r = run({"init", "-q", "-b", "main"});
    if (r.exit != 0) throw std::runtime_error("git init failed:\n" + r.describe());
  }

  fs::path dir() const { return h_.root() / "git"; }
  fs::path path(const std::string& rel) const { return dir() / rel; }
  void write(const std::string& rel, std::string_view bytes) const { write_whole_file(path(rel), bytes); }

  // The options a git command runs with (cwd below the twin, relative to the work tree as
  // CliOptions wants it), plus `extra`.
  CliOptions options(const std::string& cwd = "", std::vector<std::pair<std::string, std::string>> extra = {}) const {
    CliOptions o;
    o.cwd = (fs::path("..") / "git" / cwd).string();
    o.env = {{"GIT_CONFIG_NOSYSTEM", "1"},
             {"GIT_CONFIG_GLOBAL", "/dev/null"},
             {"GIT_AUTHOR_NAME", kAuthorName},
             {"GIT_AUTHOR_EMAIL", kAuthorEmail},
             {"GIT_COMMITTER_NAME", kAuthorName},
             {"GIT_COMMITTER_EMAIL", kAuthorEmail},
             {"GIT_AUTHOR_DATE", "@1700000000 +0000"},
             {"GIT_COMMITTER_DATE", "@1700000000 +0000"},
             {"GIT_PAGER", "cat"},
             {"GIT_EDITOR", "true"}};
    for (auto& e : extra) o.env.push_back(e);
    return o;
  }

  CliResult run(const std::vector<std::string>& args, const CliOptions& opts) {
    std::vector<std::string> argv{"/usr/bin/git"};
    argv.insert(argv.end(), args.begin(), args.end());
    return h_.run_program(argv, opts);
  }
  CliResult run(const std::vector<std::string>& args) { return run(args, options()); }
  CliResult must(const std::vector<std::string>& args) {
    CliResult r = run(args);
    EXPECT_EQ(r.exit, 0) << r.describe();
    return r;
  }
  // Commits everything in the twin with `message`.
  void commit_all(const std::string& message) {
    must({"add", "-A"});
    must({"commit", "-q", "-m", message});
  }

 private:
  CliHarness& h_;
};

}  // namespace mvcs::test
