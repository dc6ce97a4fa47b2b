#include "commands/Commands.h"
#include "commands/HookEnvironment.h"
#include "commands/SwitchReport.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Checkout.h"
#include "vcs/repo/Hooks.h"

namespace mvcs::commands {

int cmd_switch(Args& a) {
  CLI::App app{"Switch to a branch. Refuses when uncommitted changes would be overwritten.", "switch"};
  std::string branch, create, start;
  bool quiet = false, detach = false;
  app.add_option("branch", branch, "The branch to switch to (or the start point with -c)");
  app.add_option("-c,--create", create, "Create branch NEW at the start point (default HEAD) and switch to it");
  app.add_flag("-d,--detach", detach, "Switch to a commit, detaching HEAD");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    TerminalProgress progress(quiet, progress_choice);
    vcs::SwitchResult r;
    if (!create.empty()) {
      r = vcs::switch_to(repo, create, false, true, branch.empty() ? std::nullopt : std::optional(branch), progress.get());
    } else {
      if (branch.empty()) throw CLI::RequiredError("branch");
      r = vcs::switch_to(repo, branch, detach, false, std::nullopt, progress.get());
    }
    if (!quiet) print_switch(r);
    vcs::run_post_checkout(repo, r.previous, r.commit, true, hook_environment());
    return kOk;
  });
}

}  // namespace mvcs::commands
