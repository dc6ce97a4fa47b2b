#include <iostream>

#include "commands/Commands.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Remove.h"

namespace mvcs::commands {

int cmd_rm(Args& a) {
  CLI::App app{"Remove files from the index and the work tree.", "rm"};
  std::vector<std::string> paths;
  vcs::RemoveOptions o;
  bool quiet = false;
  app.add_option("paths", paths, "Files or directories to remove");
  app.add_flag("--cached", o.cached, "Only unstage; keep the work-tree files");
  app.add_flag("-f,--force", o.force, "Remove even files with uncommitted changes");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    for (const auto& p : a.after_dashdash) paths.push_back(p);
    if (paths.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, "no paths given; nothing removed");
    for (const auto& p : vcs::remove(repo, repo_paths(repo, paths), o))
      if (!quiet) std::cout << "rm '" << p << "'\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
