#include <iostream>

#include "commands/Commands.h"
#include "commands/HookEnvironment.h"
#include "commands/SwitchReport.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Branches.h"
#include "vcs/ops/Checkout.h"
#include "vcs/ops/RecreateConflict.h"
#include "vcs/repo/Hooks.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

int cmd_checkout(Args& a) {
  CLI::App app{"Switch to a branch or commit (git's form), or with `REV -- PATH...` restore paths "
               "from REV into the index and the work tree.", "checkout"};
  std::string target, create;
  bool quiet = false, merge = false;
  app.add_option("target", target, "Branch name or revision");
  app.add_option("-b", create, "Create branch NEW at the target (default HEAD) and switch to it");
  app.add_flag("-m,--merge", merge,
               "During a merge: put PATH... back in the conflicted state the merge left them in "
               "(a resolution can be redone)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    TerminalProgress progress(quiet, progress_choice);
    if (merge) {
      std::vector<std::string> paths = a.after_dashdash;
      if (!target.empty()) paths.insert(paths.begin(), target);
      if (paths.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, "checkout --merge needs the paths to re-create");
      vcs::recreate_conflicts(repo, repo_paths(repo, paths));
      if (!quiet)
        std::cout << "Recreated " << paths.size() << " merge conflict" << (paths.size() == 1 ? "" : "s") << "\n";
      return kOk;
    }
    if (!a.after_dashdash.empty()) {
      vcs::RestoreOptions o;
      o.source = target.empty() ? std::nullopt : std::optional(target);
      o.staged = o.source.has_value();
      o.worktree = true;
      vcs::restore(repo, repo_paths(repo, a.after_dashdash), o, progress.get());
      auto head = vcs::head_commit(repo);
      vcs::run_post_checkout(repo, head, head, false, hook_environment());
      return kOk;
    }
    vcs::SwitchResult r;
    if (!create.empty()) {
      r = vcs::switch_to(repo, create, false, true, target.empty() ? std::nullopt : std::optional(target), progress.get());
    } else {
      if (target.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, "checkout needs a branch, a revision, or -- PATH");
      bool is_branch = false;
      for (const auto& b : vcs::list_branches(repo)) is_branch |= b.name == target;
      r = vcs::switch_to(repo, target, !is_branch, false, std::nullopt, progress.get());
    }
    if (!quiet) print_switch(r);
    vcs::run_post_checkout(repo, r.previous, r.commit, true, hook_environment());
    return kOk;
  });
}

}  // namespace mvcs::commands
