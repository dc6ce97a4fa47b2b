#include <iostream>

#include "commands/Commands.h"
#include "commands/RemoteOptions.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/remote/Fetch.h"
#include "vcs/remote/Remotes.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::commands {

namespace {
std::string short_ref(const std::string& r) {
  for (const char* p : {"refs/heads/", "refs/tags/", "refs/remotes/"})
    if (r.rfind(p, 0) == 0) return r.substr(std::string(p).size());
  return r;
}
}  // namespace

// Prints git's summary of a fetch on stderr.
void print_fetch(const std::string& url, const vcs::FetchResult& r) {
  if (r.updated.empty()) return;
  std::cerr << "From " << url << "\n";
  for (const auto& c : r.updated) {
    std::string what;
    if (!c.old_id) what = c.local_ref.rfind("refs/tags/", 0) == 0 ? " * [new tag]         " : " * [new branch]      ";
    else if (c.forced) what = " + " + c.old_id->short_hex(7) + "..." + c.new_id.short_hex(7) + " ";
    else what = "   " + c.old_id->short_hex(7) + ".." + c.new_id.short_hex(7) + "  ";
    std::cerr << what << short_ref(c.remote_ref) << " -> " << short_ref(c.local_ref) << (c.forced ? "  (forced update)" : "")
              << "\n";
  }
  std::cerr << "Received " << r.pack.objects << " objects, " << human_bytes(r.bytes_in) << " on the wire.\n";
}

int cmd_fetch(Args& a) {
  CLI::App app{"Download objects and refs from a remote (default: the current branch's upstream, or origin).", "fetch"};
  std::string remote, token_file;
  bool quiet = false;
  app.add_option("remote", remote, "A remote name or URL");
  app.add_option("--token-file", token_file, "File holding the daemon token (default: $MVCS_TOKEN)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    auto connect = connect_options(token_file);
    if (remote.empty()) {
      remote = "origin";
      vcs::RepoTransaction t(repo, false);
      if (auto b = t.refs.head_branch())
        if (auto up = vcs::upstream_of(repo, b->substr(vcs::kBranchPrefix.size()))) remote = up->remote;
    }
    std::string url = remote;
    if (auto r = vcs::find_remote(repo, remote)) url = r->url;
    TerminalProgress progress(quiet);
    vcs::FetchResult r = vcs::fetch(repo, remote, connect, progress.get());
    if (!quiet) print_fetch(url, r);
    return kOk;
  });
}

}  // namespace mvcs::commands
