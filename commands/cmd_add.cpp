#include <iostream>

#include "commands/Commands.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Add.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

int cmd_add(Args& a) {
  CLI::App app{"Stage the current content of files. Meshes (.obj .ply .off .stl) are parsed "
               "and stored as face deltas; anything else is stored as a blob.", "add"};
  std::vector<std::string> paths;
  bool quiet = false, verbose = false, force = false, all = false;
  app.add_option("paths", paths, "Files or directories to stage");
  app.add_flag("-f,--force", force, "Also add files that .mvcsignore ignores");
  app.add_flag("-A,--all", all, "Stage every change in the whole work tree");
  app.add_flag("-v,--verbose", verbose, "Name each staged path");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    for (const auto& p : a.after_dashdash) paths.push_back(p);
    if (paths.empty() && !all) throw vcs::Error(vcs::ErrorCode::BadInput, "nothing specified, nothing added (name paths, or use -A)");
    std::vector<std::string> specs = all && paths.empty() ? std::vector<std::string>{""} : repo_paths(repo, paths);
    TerminalProgress progress(quiet, progress_choice);
    vcs::AddResult r = vcs::add(repo, specs, progress.get(), force);
    if (verbose && !quiet) {
      for (const auto& p : r.staged) std::cout << "add '" << p << "'\n";
      for (const auto& p : r.removed) std::cout << "remove '" << p << "'\n";
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
