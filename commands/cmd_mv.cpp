#include <iostream>

#include "commands/Commands.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Move.h"

namespace mvcs::commands {

int cmd_mv(Args& a) {
  CLI::App app{"Rename a tracked file or directory (in the work tree and the index). The stored "
               "objects are reused, so history follows the file (log --follow).", "mv"};
  std::vector<std::string> paths;
  bool quiet = false, force = false, verbose = false;
  app.add_option("paths", paths, "OLD NEW");
  app.add_flag("-f,--force", force, "Overwrite an existing destination file");
  app.add_flag("-v,--verbose", verbose, "Name each moved file");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    for (const auto& p : a.after_dashdash) paths.push_back(p);
    if (paths.size() != 2) throw vcs::Error(vcs::ErrorCode::BadInput, "usage: mvcs mv OLD NEW");
    auto rp = repo_paths(repo, paths);
    for (const auto& [from, to] : vcs::move(repo, rp[0], rp[1], force))
      if (verbose && !quiet) std::cout << "Renaming " << from << " to " << to << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
