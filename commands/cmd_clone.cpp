#include <iostream>

#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/RemoteOptions.h"
#include "commands/TerminalProgress.h"
#include "commands/TransferReport.h"
#include "vcs/remote/Clone.h"

namespace mvcs::commands {

int cmd_clone(Args& a) {
  CLI::App app{"Clone a repository into a new directory (remote 'origin', its HEAD branch checked out).", "clone"};
  std::string src, dir, token_file;
  bool quiet = false, bare = false;
  app.add_option("source", src, "Path, file://, ssh (host:path, ssh://host[:port]/path) or mvcs://host[:port]/path")->required();
  app.add_option("dir", dir, "The new directory (default: the source's last path component)");
  app.add_flag("--bare", bare, "Make a bare repository (no work tree), mirroring the remote's branches");
  app.add_option("--token-file", token_file, "File holding the daemon token (default: $MVCS_TOKEN)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto connect = connect_options(token_file);
    if (dir.empty()) dir = vcs::default_clone_dir(src);
    if (!quiet) std::cerr << "Cloning into " << (bare ? "bare repository " : "") << "'" << dir << "'...\n";
    TerminalProgress progress(quiet, progress_choice);
    vcs::CloneResult r = vcs::clone(src, dir, bare, connect, progress.get(), reflog_identity(nullptr));
    if (!quiet) {
      print_received(r.fetched);
      if (r.fetched.remote.refs.empty()) std::cerr << "warning: You appear to have cloned an empty repository.\n";
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
