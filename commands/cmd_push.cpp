#include <iostream>

#include "commands/Commands.h"
#include "commands/RemoteOptions.h"
#include "commands/TerminalProgress.h"
#include "commands/TransferReport.h"
#include "commands/UserPaths.h"
#include "vcs/remote/Push.h"
#include "vcs/remote/Remotes.h"
#include "vcs/store/Refs.h"

namespace mvcs::commands {

int cmd_push(Args& a) {
  CLI::App app{"Send branches (and with --tags, tags) to a remote. Refuses non-fast-forward updates "
               "unless --force. As git's push.default=simple, a branch with no upstream is not pushed to the "
               "default remote by a bare 'mvcs push': use 'mvcs push -u REMOTE BRANCH'.", "push"};
  std::string remote, branch, token_file;
  bool quiet = false, force = false, tags = false, set_upstream = false, no_verify = false;
  app.add_option("remote", remote, "A remote name or URL (default: the upstream's remote, or origin)");
  app.add_option("branch", branch, "BRANCH or LOCAL:REMOTE (default: the current branch)");
  app.add_flag("-f,--force", force, "Update remote refs even when it is not a fast-forward");
  app.add_flag("--tags", tags, "Push all tags as well");
  app.add_flag("-u,--set-upstream", set_upstream, "Make the remote branch the upstream of the local one");
  app.add_flag("--no-verify", no_verify, "Do not run the pre-push hook");
  app.add_option("--token-file", token_file, "File holding the daemon token (default: $MVCS_TOKEN)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    auto connect = connect_options(token_file, &repo);
    const bool remote_named = !remote.empty();
    if (remote.empty()) remote = vcs::default_remote(repo);
    // git's push.default=simple: to the remote it fetches from, a branch goes only to its
    // upstream; one without an upstream is named (push REMOTE BRANCH) or given one (-u).
    vcs::CurrentBranch current = vcs::current_branch(repo);
    if (branch.empty() && !set_upstream && !tags && current.branch && !current.upstream &&
        (!remote_named || remote == vcs::default_remote(repo)))
      throw vcs::Error(vcs::ErrorCode::Refused, "The current branch " + *current.branch +
                                                    " has no upstream branch.\nTo push the current branch and set the "
                                                    "remote as upstream, use\n\n    mvcs push --set-upstream " +
                                                    remote + " " + *current.branch + "\n");
    std::optional<vcs::PushSpec> spec = vcs::push_spec(branch, current.branch, tags, force);
    std::vector<vcs::PushSpec> specs;
    if (spec) specs.push_back(*spec);
    TerminalProgress progress(quiet, progress_choice);
    vcs::PushResult r = vcs::push(repo, remote, specs, tags, connect, progress.get(), !no_verify);
    if (set_upstream && spec) {
      std::string local = vcs::short_ref_name(spec->local_ref);
      vcs::set_upstream(repo, local, {remote, spec->remote_ref});
      if (!quiet)
        std::cerr << "branch '" << local << "' set up to track '" << remote << "/"
                  << vcs::short_ref_name(spec->remote_ref) << "'.\n";
    }
    if (!quiet) print_push(r);
    return kOk;
  });
}

}  // namespace mvcs::commands
