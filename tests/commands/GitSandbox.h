// git beside mvcs, for tests that run one scenario through both tools and compare the
// shape of what they print and their exit codes (git on a text file, mvcs on a mesh).
// The one place that says how git runs in a test: the harness's environment rules plus
// a fixed identity and dates, no system or global config, a pager that prints, and none
// of the parent's GIT_DIR, GIT_WORK_TREE, GIT_INDEX_FILE or GIT_EXTERNAL_DIFF, so its ids
// and messages are reproducible. GitTwin (GitTwin.h) builds on it.
//
//   mvcs::test::CliHarness h;
//   mvcs::test::GitSandbox git(h);           // <tmp>/git, `git init -q -b main` done
//   git.write("a.txt", "one\n");
//   git.must({"add", "a.txt"});
//   CliResult r = git.run({"status"});    // r.exit, r.out, r.err as for mvcs
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {

inline constexpr const char* kGit = "/usr/bin/git";

class GitSandbox {
 public:
  // The repository is `h`'s root()/git, beside its mvcs work tree, or with `in_work_tree`
  // `h`'s work tree itself (a harness of git's own).
  explicit GitSandbox(CliHarness& h, bool in_work_tree = false) : h_(h), in_work_tree_(in_work_tree) {
    fs::create_directories(dir());
    CliResult r = run({"init", "-q", "-b", "main"});
    if (r.exit != 0) throw std::runtime_error("git init failed:\n" + r.describe());
  }

  fs::path dir() const { return in_work_tree_ ? h_.work() : h_.root() / "git"; }
  fs::path path(const std::string& rel) const { return dir() / rel; }
  void write(const std::string& rel, std::string_view bytes) const { write_whole_file(path(rel), bytes); }

  // `o` with git's environment put before its own (which wins), its cwd taken below the
  // repository, and `date` (Unix seconds, +0000) and `author` as author and committer.
  CliOptions with_git_env(CliOptions o, int64_t date = 1700000000, const std::string& author = kAuthorName,
                          const std::string& editor = "true") const {
    const std::string when = "@" + std::to_string(date) + " +0000";
    std::vector<std::pair<std::string, std::string>> env{
        {"GIT_CONFIG_NOSYSTEM", "1"},  {"GIT_CONFIG_GLOBAL", "/dev/null"}, {"GIT_AUTHOR_NAME", author},
        {"GIT_AUTHOR_EMAIL", kAuthorEmail}, {"GIT_COMMITTER_NAME", author},  {"GIT_COMMITTER_EMAIL", kAuthorEmail},
        {"GIT_AUTHOR_DATE", when},     {"GIT_COMMITTER_DATE", when},       {"GIT_PAGER", "cat"},
        {"GIT_EDITOR", editor}};
    for (const char* k : {"GIT_DIR", "GIT_WORK_TREE", "GIT_INDEX_FILE", "GIT_EXTERNAL_DIFF"}) {
      bool set = false;
      for (const auto& e : o.env) set = set || e.first == k;
      if (!set) o.unset_env.push_back(k);
    }
    o.env.insert(o.env.begin(), env.begin(), env.end());
    if (!in_work_tree_) o.cwd = (fs::path("..") / "git" / o.cwd).string();
    return o;
  }
  // The options a git command runs with (cwd below the repository), plus `extra`.
  CliOptions options(const std::string& cwd = "", std::vector<std::pair<std::string, std::string>> extra = {}) const {
    CliOptions o;
    o.cwd = cwd;
    o.env = std::move(extra);
    return with_git_env(std::move(o));
  }

  // Runs git with `opts` as options() or with_git_env() made them.
  CliResult run(const std::vector<std::string>& args, const CliOptions& opts) {
    std::vector<std::string> argv{kGit};
    argv.insert(argv.end(), args.begin(), args.end());
    return h_.run_program(argv, opts);
  }
  CliResult run(const std::vector<std::string>& args) { return run(args, options()); }
  CliResult must(const std::vector<std::string>& args) {
    CliResult r = run(args);
    EXPECT_EQ(r.exit, 0) << r.describe();
    return r;
  }
  // Commits everything in the repository with `message`.
  void commit_all(const std::string& message) {
    must({"add", "-A"});
    must({"commit", "-q", "-m", message});
  }

 private:
  CliHarness& h_;
  bool in_work_tree_;
};

}  // namespace mvcs::test
