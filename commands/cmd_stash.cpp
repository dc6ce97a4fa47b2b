#include <iostream>

#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "commands/PathDiffFormat.h"
#include "commands/StatusReport.h"
#include "vcs/history/Diff.h"
#include "vcs/ops/Stash.h"
#include "vcs/ops/Status.h"

namespace mvcs::commands {
namespace {

// "stash@{N}" or "N".
size_t parse_entry(const std::string& s) {
  std::string digits = s;
  if (s.rfind("stash@{", 0) == 0 && s.back() == '}') digits = s.substr(7, s.size() - 8);
  if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos)
    throw vcs::Error(vcs::ErrorCode::BadInput, "'" + s + "' is not a stash entry (stash@{N} or N)");
  return std::stoul(digits);
}

// stash show [-p]: what entry N changed against the commit it was made on, as git's
// diffstat (or per path, with -p).
int show_entry(vcs::Repository& repo, size_t n, bool patch) {
  auto entries = vcs::stash_list(repo);
  if (n >= entries.size())
    throw vcs::Error(vcs::ErrorCode::NotFound, entries.empty() ? "no stash entries found" : "stash@{" + std::to_string(n) + "} does not exist");
  vcs::DiffRequest req;
  req.old_side = {vcs::DiffSide::Kind::Commit, entries[n].id.hex() + "^1"};
  req.new_side = {vcs::DiffSide::Kind::Commit, entries[n].id.hex()};
  auto diffs = vcs::diff(repo, req);
  if (patch)
    for (const auto& d : diffs) print_patch(std::cout, d);
  else if (!diffs.empty())
    print_diff_stat(std::cout, diffs);
  return kOk;
}

}  // namespace

int cmd_stash(Args& a) {
  CLI::App app{"Set local changes to tracked files aside and bring them back: stash [push [-m MSG]], "
               "list, show [-p] [ENTRY], pop [ENTRY], apply [ENTRY], drop [ENTRY] (ENTRY: stash@{N} or N, default 0). "
               "pop and apply then print the status, as git does.", "stash"};
  std::vector<std::string> words;
  std::string message;
  bool quiet = false, patch = false;
  app.add_option("action", words, "push (default), list, show, pop, apply or drop, then an entry");
  app.add_flag("-p,--patch", patch, "show: per path, the mesh diff's summary (other files: \"Binary files ... differ\")");
  app.add_option("-m,--message", message, "push: describe the entry");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    std::string action = words.empty() ? "push" : words[0];
    if (words.size() > 2 || (words.size() == 2 && (action == "push" || action == "list")))
      throw vcs::Error(vcs::ErrorCode::BadInput, "too many arguments for stash " + action);
    size_t n = words.size() == 2 ? parse_entry(words[1]) : 0;
    if (action == "push") {
      auto r = vcs::stash_push(repo, app.count("-m") ? std::optional(message) : std::nullopt, current_identity(repo));
      if (!quiet) std::cout << (r.nothing ? "No local changes to save" : "Saved working directory and index state " + r.entry.message) << "\n";
      return kOk;
    }
    if (app.count("-m")) throw vcs::Error(vcs::ErrorCode::BadInput, "-m is for stash push");
    if (action == "list") {
      for (const auto& e : vcs::stash_list(repo)) std::cout << "stash@{" << e.index << "}: " << e.message << "\n";
      return kOk;
    }
    if (patch && action != "show") throw vcs::Error(vcs::ErrorCode::BadInput, "-p is for stash show");
    if (action == "show") return show_entry(repo, n, patch);
    if (action == "pop" || action == "apply") {
      auto e = vcs::stash_apply(repo, n, action == "pop");
      if (!quiet) print_status(std::cout, vcs::status(repo));
      if (!quiet && action == "pop") std::cout << "Dropped stash@{" << n << "} (" << e.id.short_hex(7) << ")\n";
      return kOk;
    }
    if (action == "drop") {
      auto e = vcs::stash_drop(repo, n);
      if (!quiet) std::cout << "Dropped stash@{" << n << "} (" << e.id.short_hex(7) << ")\n";
      return kOk;
    }
    throw vcs::Error(vcs::ErrorCode::BadInput, "unknown stash action '" + action + "' (push, list, show, pop, apply, drop)");
  });
}

}  // namespace mvcs::commands
