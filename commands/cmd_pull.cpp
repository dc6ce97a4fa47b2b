#include "commands/Commands.h"
#include "commands/HookEnvironment.h"
#include "commands/Identity.h"
#include "commands/MergeReport.h"
#include "commands/RemoteOptions.h"
#include "commands/TerminalProgress.h"
#include "commands/TransferReport.h"
#include "commands/UserPaths.h"
#include "vcs/remote/Pull.h"

namespace mvcs::commands {

int cmd_pull(Args& a) {
  CLI::App app{"Fetch from a remote and merge its branch into the current one, as 'mvcs merge' does: a fast-forward when possible, else a three-way merge that commits or stops on conflicts (exit 1).", "pull"};
  std::string remote, branch, token_file;
  bool quiet = false;
  app.add_option("remote", remote, "A remote name or URL (default: the current branch's upstream)");
  app.add_option("branch", branch, "The remote branch (default: the upstream's)");
  app.add_option("--token-file", token_file, "File holding the daemon token (default: $MVCS_TOKEN)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    auto connect = connect_options(token_file, &repo);
    TerminalProgress progress(quiet, progress_choice);
    vcs::MergeOptions merge;
    merge.author = merge.committer = identity_if_known(repo);
    merge.hook_env = hook_environment();
    vcs::PullResult r = vcs::pull(repo, remote.empty() ? std::nullopt : std::optional(remote),
                                  branch.empty() ? std::nullopt : std::optional(branch), connect, merge,
                                  progress.get());
    if (!quiet) print_fetch(r.fetched);
    return print_merge(r.integrated, quiet);
  });
}

}  // namespace mvcs::commands
