#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <iostream>

#include "commands/CommitFormat.h"
#include "commands/Commands.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/history/Log.h"
#include "vcs/ops/Bisect.h"

namespace mvcs::commands {
namespace {

using vcs::BisectStep;

vcs::LogEntry commit_entry(vcs::Repository& repo, const objects::ObjectId& id, bool with_changes) {
  vcs::LogOptions o;
  o.revisions = {id.hex()};
  o.max_count = 1;
  o.with_changes = with_changes;
  return vcs::log(repo, o).at(0);
}

// git's lines for each step. Returns whether the search is over.
bool print_step(vcs::Repository& repo, const BisectStep& s) {
  switch (s.kind) {
    case BisectStep::Kind::Waiting:
      if (!s.have_bad && !s.have_good) std::cout << "status: waiting for both good and bad commits\n";
      else if (!s.have_good) std::cout << "status: waiting for good commit(s), bad commit known\n";
      else std::cout << "status: waiting for bad commit, good commit(s) known\n";
      return false;
    case BisectStep::Kind::Testing: {
      std::string subject = commit_entry(repo, s.commit, false).commit.message;
      std::cout << "Bisecting: " << s.left << " revision" << (s.left == 1 ? "" : "s") << " left to test after this (roughly "
                << s.steps << " step" << (s.steps == 1 ? "" : "s") << ")\n"
                << "[" << s.commit.hex() << "] " << subject.substr(0, subject.find('\n')) << "\n";
      return false;
    }
    case BisectStep::Kind::Found:
      std::cout << s.commit.hex() << " is the first bad commit\n";
      print_commit(std::cout, commit_entry(repo, s.commit, true), {}, "", "", true);
      return true;
    case BisectStep::Kind::OnlySkipped:
      std::cout << "There are only 'skip'ped commits left to test.\nThe first bad commit could be any of:\n";
      for (const auto& id : s.suspects) std::cout << id.hex() << "\n";
      std::cout << "We cannot bisect more!\n";
      return true;
  }
  return true;
}

// Runs `argv` in the current directory and returns its exit status, or -1 when it could
// not be started or was killed by a signal.
int run_check(const std::vector<std::string>& argv) {
  std::vector<char*> c;
  for (const auto& s : argv) c.push_back(const_cast<char*>(s.c_str()));
  c.push_back(nullptr);
  std::cout.flush();
  pid_t pid = ::fork();
  if (pid < 0) throw vcs::Error(vcs::ErrorCode::Io, std::string("cannot start the check: ") + std::strerror(errno));
  if (pid == 0) {
    ::execvp(c[0], c.data());
    std::fprintf(stderr, "mvcs: error: cannot run '%s': %s\n", c[0], std::strerror(errno));
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// `bisect run`: git's rule for the check's exit status: 0 good, 125 skip, 1 to 127 bad,
// anything else (a signal, 128 and above) stops the run.
int bisect_run(vcs::Repository& repo, const std::vector<std::string>& check, vcs::Progress* progress) {
  if (check.empty()) throw CLI::ValidationError("run", "needs a command to run (e.g. mvcs bisect run ./check.sh)");
  if (!vcs::bisect_in_progress(repo))
    throw vcs::Error(vcs::ErrorCode::Refused, "no bisect in progress; 'mvcs bisect start BAD GOOD' begins one");
  for (;;) {
    std::string shown;
    for (const auto& w : check) shown += (shown.empty() ? "" : " ") + w;
    std::cout << "running  '" << shown << "'\n";
    int status = run_check(check);
    if (status < 0 || status >= 128)
      throw vcs::Error(vcs::ErrorCode::Refused, "bisect run failed: '" + shown + "' exited with " +
                                                    (status < 0 ? std::string("a signal") : std::to_string(status)) +
                                                    "; the bisect is still in progress");
    vcs::BisectMark mark = status == 0 ? vcs::BisectMark::Good
                           : status == 125 ? vcs::BisectMark::Skip
                                           : vcs::BisectMark::Bad;
    BisectStep s = vcs::bisect_mark(repo, mark, {}, progress);
    if (print_step(repo, s)) {
      if (s.kind == BisectStep::Kind::Found) std::cout << "bisect found first bad commit\n";
      return s.kind == BisectStep::Kind::Found ? kOk : kNo;
    }
  }
}

}  // namespace

int cmd_bisect(Args& a) {
  CLI::App app{"Find the commit that broke something by binary search, as git bisect does.\n"
               "  mvcs bisect start [BAD [GOOD...]]   begin (HEAD is remembered)\n"
               "  mvcs bisect bad [REV] | good [REV...] | skip [REV...]\n"
               "                                      mark, then the next commit to test is checked out\n"
               "  mvcs bisect run CMD [ARGS...]       mark by CMD's exit status (0 good, 125 skip, 1-127 bad)\n"
               "                                      until the first bad commit is found, e.g.\n"
               "                                      mvcs bisect run mvcs lint --strict ship.obj\n"
               "  mvcs bisect reset                   end, and go back where start was",
               "bisect"};
  std::string action;
  std::vector<std::string> words;
  bool quiet = false;
  app.add_option("action", action, "start, bad, good, skip, run or reset")
      ->required()
      ->check(CLI::IsMember({"start", "bad", "good", "skip", "run", "reset"}));
  app.add_option("words", words, "The revisions (start, bad, good, skip) or the command (run)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  // What follows `run` is the check's own command line, options included: CLI11 must not see it.
  Args parse = a;
  std::vector<std::string> check;
  if (a.argc > 2 && std::string_view(a.argv[1]) == "run") {
    for (int i = 2; i < a.argc; ++i) check.emplace_back(a.argv[i]);
    check.insert(check.end(), a.after_dashdash.begin(), a.after_dashdash.end());
    parse.argc = 2;
  }
  return run_command(app, parse, [&] {
    auto repo = open_here();
    TerminalProgress progress(quiet, progress_choice);
    if (action == "run") return bisect_run(repo, check, progress.get());
    if (action == "reset") {
      std::string back = vcs::bisect_reset(repo, progress.get());
      if (!quiet) std::cout << "Switched back to " << (back.size() == 64 ? "commit " + back.substr(0, 7) : "branch '" + back + "'") << "\n";
      return kOk;
    }
    BisectStep s;
    if (action == "start") {
      std::optional<std::string> bad;
      std::vector<std::string> good;
      if (!words.empty()) bad = words[0];
      good.assign(words.begin() + std::min<size_t>(1, words.size()), words.end());
      s = vcs::bisect_start(repo, bad, good, progress.get());
    } else {
      auto mark = action == "bad" ? vcs::BisectMark::Bad : action == "good" ? vcs::BisectMark::Good : vcs::BisectMark::Skip;
      s = vcs::bisect_mark(repo, mark, words, progress.get());
    }
    if (!quiet) print_step(repo, s);
    return kOk;
  });
}

}  // namespace mvcs::commands
