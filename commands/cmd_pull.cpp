#include <iostream>

#include "commands/Commands.h"
#include "commands/RemoteOptions.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/Pull.h"
#include "vcs/Remotes.h"

namespace mvcs::commands {

void print_fetch(const std::string& url, const vcs::FetchResult& r);

int cmd_pull(Args& a) {
  CLI::App app{"Fetch from a remote and bring the current branch up to it (fast-forward only for now).", "pull"};
  std::string remote, branch, token_file;
  bool quiet = false;
  app.add_option("remote", remote, "A remote name or URL (default: the current branch's upstream)");
  app.add_option("branch", branch, "The remote branch (default: the upstream's)");
  app.add_option("--token-file", token_file, "File holding the daemon token (default: $MVCS_TOKEN)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    auto connect = connect_options(token_file);
    TerminalProgress progress(quiet);
    vcs::PullResult r = vcs::pull(repo, remote.empty() ? std::nullopt : std::optional(remote),
                                  branch.empty() ? std::nullopt : std::optional(branch), connect, progress.get());
    if (quiet) return kOk;
    std::string url = r.remote;
    if (auto rm = vcs::find_remote(repo, r.remote)) url = rm->url;
    print_fetch(url, r.fetched);
    const auto& i = r.integrated;
    if (i.kind == vcs::IntegrateResult::Kind::UpToDate) {
      std::cout << "Already up to date.\n";
    } else {
      std::cout << "Updating " << (i.old_head ? i.old_head->short_hex(7) : std::string("(unborn)")) << ".."
                << i.new_head.short_hex(7) << "\nFast-forward\n " << i.files_written << " files written, "
                << i.files_removed << " removed\n";
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
