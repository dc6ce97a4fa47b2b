#include <iostream>

#include "commands/Commands.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Branches.h"
#include "vcs/remote/Remotes.h"

namespace mvcs::commands {

int cmd_branch(Args& a) {
  CLI::App app{"List branches; with NAME create one at REV (default HEAD); with -d/-D delete one.", "branch"};
  std::string name, start = "HEAD";
  bool quiet = false, del = false, force_del = false, remotes = false, all = false;
  app.add_option("name", name, "Branch to create or delete");
  app.add_option("start", start, "Where a new branch starts");
  app.add_flag("-d,--delete", del, "Delete a branch that is merged into HEAD");
  app.add_flag("-D", force_del, "Delete a branch even if not merged");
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
    for (const auto& b : vcs::list_branches(repo)) std::cout << (b.current ? "* " : "  ") << b.name << "\n";
    if (all)
      for (const auto& [name, id] : vcs::list_remote_branches(repo)) std::cout << "  remotes/" << name << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
