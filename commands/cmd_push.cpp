#include <iostream>

#include "commands/Commands.h"
#include "commands/RemoteOptions.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/remote/Push.h"
#include "vcs/remote/Remotes.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::commands {

int cmd_push(Args& a) {
  CLI::App app{"Send branches (and with --tags, tags) to a remote. Refuses non-fast-forward updates "
               "unless --force.", "push"};
  std::string remote, branch, token_file;
  bool quiet = false, force = false, tags = false, set_upstream = false;
  app.add_option("remote", remote, "A remote name or URL (default: the upstream's remote, or origin)");
  app.add_option("branch", branch, "BRANCH or LOCAL:REMOTE (default: the current branch)");
  app.add_flag("-f,--force", force, "Update remote refs even when it is not a fast-forward");
  app.add_flag("--tags", tags, "Push all tags as well");
  app.add_flag("-u,--set-upstream", set_upstream, "Make the remote branch the upstream of the local one");
  app.add_option("--token-file", token_file, "File holding the daemon token (default: $MVCS_TOKEN)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    auto connect = connect_options(token_file);
    std::optional<std::string> current;
    {
      vcs::RepoTransaction t(repo, false);
      if (auto b = t.refs.head_branch()) current = b->substr(vcs::kBranchPrefix.size());
    }
    std::optional<vcs::Upstream> up = current ? vcs::upstream_of(repo, *current) : std::nullopt;
    if (remote.empty()) remote = up ? up->remote : "origin";
    std::vector<vcs::PushSpec> specs;
    std::string local = branch, dst = branch;
    if (auto colon = branch.find(':'); colon != std::string::npos) {
      local = branch.substr(0, colon);
      dst = branch.substr(colon + 1);
    }
    if (local.empty()) {
      if (!current && !tags)
        throw vcs::Error(vcs::ErrorCode::Refused, "You are not currently on a branch; name the branch to push.");
      if (current) local = dst = *current;
    }
    auto full = [](const std::string& n) {
      return n.rfind("refs/", 0) == 0 ? n : std::string(vcs::kBranchPrefix) + n;
    };
    if (!local.empty()) specs.push_back({full(local), full(dst), force});
    TerminalProgress progress(quiet);
    vcs::PushResult r = vcs::push(repo, remote, specs, tags, connect, progress.get());
    if (set_upstream && !local.empty()) {
      vcs::set_upstream(repo, local, {remote, full(dst)});
      if (!quiet) std::cerr << "branch '" << local << "' set up to track '" << remote << "/" << dst << "'.\n";
    }
    if (quiet) return kOk;
    if (r.all_up_to_date()) {
      std::cerr << "Everything up-to-date\n";
      return kOk;
    }
    std::string url = remote;
    if (auto rm = vcs::find_remote(repo, remote)) url = rm->url;
    std::cerr << "To " << url << "\n";
    auto short_ref = [](const std::string& n) {
      for (std::string_view p : {vcs::kBranchPrefix, vcs::kTagPrefix})
        if (n.rfind(p, 0) == 0) return n.substr(p.size());
      return n;
    };
    for (const auto& p : r.refs) {
      if (p.up_to_date) continue;
      std::string what = !p.old_id ? (p.remote_ref.rfind("refs/tags/", 0) == 0 ? " * [new tag]         " : " * [new branch]      ")
                         : p.forced ? " + " + p.old_id->short_hex(7) + "..." + p.new_id.short_hex(7) + " "
                                    : "   " + p.old_id->short_hex(7) + ".." + p.new_id.short_hex(7) + "  ";
      std::cerr << what << short_ref(p.local_ref) << " -> " << short_ref(p.remote_ref)
                << (p.forced ? " (forced update)" : "") << "\n";
    }
    std::cerr << "Sent " << r.pack.objects << " objects, " << human_bytes(r.bytes_out) << " on the wire.\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
