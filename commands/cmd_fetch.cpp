#include "commands/Commands.h"
#include "commands/RemoteOptions.h"
#include "commands/TerminalProgress.h"
#include "commands/TransferReport.h"
#include "commands/UserPaths.h"
#include "vcs/remote/Fetch.h"
#include "vcs/remote/Remotes.h"

namespace mvcs::commands {

int cmd_fetch(Args& a) {
  CLI::App app{"Download objects and refs from a remote (default: the current branch's upstream, or origin).", "fetch"};
  std::string remote, token_file;
  bool quiet = false;
  app.add_option("remote", remote, "A remote name or URL");
  app.add_option("--token-file", token_file, "File holding the daemon token (default: $MVCS_TOKEN)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    auto connect = connect_options(token_file, &repo);
    if (remote.empty()) remote = vcs::default_remote(repo);
    TerminalProgress progress(quiet, progress_choice);
    vcs::FetchResult r = vcs::fetch(repo, remote, connect, progress.get());
    if (!quiet) print_fetch(r);
    return kOk;
  });
}

}  // namespace mvcs::commands
