#include <iostream>

#include "commands/Commands.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Merge.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::commands {

int cmd_resolve(Args& a) {
  CLI::App app{"Settle an unmerged path of the merge in progress. A mesh is merged again with the "
               "chosen side for each region conflict (--ours/--theirs choose it for all) and written "
               "to the work tree; once every conflict has a side the path is staged. A whole-file "
               "conflict takes the chosen side's file.", "resolve"};
  std::string path;
  bool ours = false, theirs = false, quiet = false;
  std::vector<std::string> regions;
  app.add_option("path", path, "The unmerged path")->required();
  app.add_flag("--ours", ours, "Take ours for every conflict of PATH");
  app.add_flag("--theirs", theirs, "Take theirs for every conflict of PATH");
  app.add_option("--conflict", regions, "N=ours|theirs: the side for conflict N (repeatable)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    if (int(ours) + int(theirs) + int(!regions.empty()) != 1)
      throw CLI::ValidationError("give exactly one of --ours, --theirs and --conflict N=SIDE");
    vcs::ResolveChoice choice;
    if (ours) choice.all = core::merge::Side::Ours;
    if (theirs) choice.all = core::merge::Side::Theirs;
    for (const std::string& r : regions) {
      size_t eq = r.find('=');
      std::string n = r.substr(0, eq), side = eq == r.npos ? "" : r.substr(eq + 1);
      if (n.empty() || n.find_first_not_of("0123456789") != n.npos || (side != "ours" && side != "theirs"))
        throw CLI::ValidationError("--conflict " + r + ": expected N=ours or N=theirs");
      choice.regions[uint32_t(std::stoul(n))] = side == "ours" ? core::merge::Side::Ours : core::merge::Side::Theirs;
    }
    auto repo = open_here();
    std::string repo_path = vcs::to_repo_path(repo.work_tree(), std::filesystem::current_path(), path);
    vcs::ResolveResult r = vcs::resolve(repo, repo_path, choice);
    if (quiet) return kOk;
    if (r.resolved) {
      std::cout << "Resolved " << repo_path;
      if (r.faces) std::cout << " (" << r.faces << " faces)";
      std::cout << "; staged.\n";
    } else {
      std::cout << "Updated " << repo_path << " (" << r.faces << " faces); still to choose: conflict";
      for (size_t i = 0; i < r.pending.size(); ++i) std::cout << (i ? ", " : " ") << r.pending[i];
      std::cout << "\n";
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
