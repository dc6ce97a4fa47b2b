#include <iostream>

#include "commands/Commands.h"
#include "commands/UserPaths.h"
#include "vcs/history/Log.h"
#include "vcs/ops/Branches.h"
#include "vcs/remote/Remotes.h"
#include "vcs/store/Refs.h"

namespace mvcs::commands {
namespace {

std::string subject_of(vcs::Repository& repo, const objects::ObjectId& id) {
  vcs::LogOptions o;
  o.revisions = {id.hex()};
  o.max_count = 1;
  const std::string& m = vcs::log(repo, o).at(0).commit.message;
  return m.substr(0, m.find('\n'));
}

// git branch -v: "* NAME  ID SUBJECT", the names padded to one width; -vv adds the
// upstream in brackets.
void print_verbose(vcs::Repository& repo, const std::vector<vcs::BranchInfo>& branches, bool upstreams) {
  size_t width = 0;
  for (const auto& b : branches) width = std::max(width, b.name.size());
  for (const auto& b : branches) {
    std::cout << (b.current ? "* " : "  ") << b.name << std::string(width - b.name.size(), ' ') << " "
              << b.commit.short_hex(7) << " ";
    if (upstreams)
      if (auto u = vcs::upstream_of(repo, b.name))
        std::cout << "[" << u->remote << "/" << vcs::short_ref_name(u->merge_ref) << "] ";
    std::cout << subject_of(repo, b.commit) << "\n";
  }
}

}  // namespace


int cmd_branch(Args& a) {
  CLI::App app{"List branches (-v: with their commits); with NAME create one at REV (default HEAD); with "
               "-d/-D delete one; with -m [OLD] NEW rename one (default the current one).", "branch"};
  std::string name, start = "HEAD";
  bool quiet = false, del = false, force_del = false, remotes = false, all = false, move = false, force_move = false;
  int verbose = 0;
  app.add_option("name", name, "Branch to create or delete");
  app.add_option("start", start, "Where a new branch starts");
  app.add_flag("-d,--delete", del, "Delete a branch that is merged into HEAD");
  app.add_flag("-D", force_del, "Delete a branch even if not merged");
  app.add_flag("-m,--move", move, "Rename a branch: -m OLD NEW, or -m NEW for the current one");
  app.add_flag("-M", force_move, "Rename even over an existing branch");
  app.add_flag("-v,--verbose", verbose, "List with each branch's commit and subject; twice (-vv) with its upstream");
  app.add_flag("-r,--remotes", remotes, "List the tracking branches (origin/main)");
  app.add_flag("-a,--all", all, "List local and tracking branches");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    if (del || force_del) {
      if (name.empty()) throw CLI::RequiredError("name");
      auto id = vcs::delete_branch(repo, name, force_del);
      if (!quiet) std::cout << "Deleted branch " << name << " (was " << id.short_hex(7) << ").\n";
      return kOk;
    }
    if (move || force_move) {
      if (name.empty()) throw CLI::RequiredError("name");
      std::string old_name = name, new_name = start;
      if (!app.count("start")) {  // -m NEW: the current branch
        auto current = vcs::current_branch(repo).branch;
        if (!current) throw vcs::Error(vcs::ErrorCode::Refused, "HEAD is detached: name the branch to rename (-m OLD NEW)");
        old_name = *current;
        new_name = name;
      }
      vcs::rename_branch(repo, old_name, new_name, force_move);
      return kOk;
    }
    if (!name.empty()) {
      vcs::create_branch(repo, name, start);
      return kOk;
    }
    if (quiet) return kOk;
    if (remotes) {
      for (const auto& [name, id] : vcs::list_remote_branches(repo)) std::cout << "  " << name << "\n";
      return kOk;
    }
    if (auto head = vcs::detached_head(repo)) std::cout << "* (HEAD detached at " << head->short_hex(7) << ")\n";
    if (verbose) {
      print_verbose(repo, vcs::list_branches(repo), verbose > 1);
      return kOk;
    }
    for (const auto& b : vcs::list_branches(repo)) std::cout << (b.current ? "* " : "  ") << b.name << "\n";
    if (all)
      for (const auto& [name, id] : vcs::list_remote_branches(repo)) std::cout << "  remotes/" << name << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
