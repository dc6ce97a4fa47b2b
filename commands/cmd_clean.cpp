#include <filesystem>
#include <iostream>

#include "commands/Commands.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Clean.h"

namespace mvcs::commands {

int cmd_clean(Args& a) {
  CLI::App app{"Remove untracked files from the work tree, as git clean does. Refuses without -n or -f. "
               "Ignored files (.mvcsignore) stay unless -x; untracked directories stay unless -d.", "clean"};
  std::vector<std::string> paths;
  vcs::CleanOptions o;
  bool force = false, quiet = false;
  app.add_option("paths", paths, "Clean only these files or directories");
  app.add_flag("-n,--dry-run", o.dry_run, "Only say what would be removed");
  app.add_flag("-f,--force", force, "Remove them");
  app.add_flag("-d", o.directories, "Also remove untracked directories");
  app.add_flag("-x", o.ignored_too, "Also remove ignored files");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    if (!force && !o.dry_run)
      throw vcs::Error(vcs::ErrorCode::Refused, "clean refuses to remove anything without -f (or -n to see what it would)");
    auto repo = open_here();
    for (const auto& p : a.after_dashdash) paths.push_back(p);
    o.paths = repo_paths(repo, paths);
    std::vector<std::string> removed = vcs::clean(repo, o);
    if (quiet && !o.dry_run) return kOk;
    // Paths as git prints them: relative to where the command runs.
    const auto here = std::filesystem::current_path();
    for (const std::string& p : removed) {
      bool dir = p.back() == '/';
      std::string shown = (repo.work_tree() / p.substr(0, p.size() - dir)).lexically_relative(here).string();
      std::cout << (o.dry_run ? "Would remove " : "Removing ") << shown << (dir ? "/" : "") << "\n";
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
