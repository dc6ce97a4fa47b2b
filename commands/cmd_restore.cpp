#include <iostream>

#include "commands/Commands.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Checkout.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

int cmd_restore(Args& a) {
  CLI::App app{"Restore work-tree files from the index (default), or with --staged the index from "
               "HEAD; --source takes either from a revision.", "restore"};
  std::vector<std::string> paths;
  vcs::RestoreOptions o;
  std::string source;
  bool quiet = false, worktree = false;
  app.add_option("paths", paths, "Files or directories to restore");
  app.add_option("-s,--source", source, "Restore from this revision");
  app.add_flag("-S,--staged", o.staged, "Restore the index");
  app.add_flag("-W,--worktree", worktree, "Restore the work tree (the default without --staged)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    for (const auto& p : a.after_dashdash) paths.push_back(p);
    if (paths.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, "you must name at least one path to restore");
    if (!source.empty()) o.source = source;
    o.worktree = worktree || !o.staged;
    TerminalProgress progress(quiet, progress_choice);
    vcs::restore(repo, repo_paths(repo, paths), o, progress.get());
    return kOk;
  });
}

}  // namespace mvcs::commands
