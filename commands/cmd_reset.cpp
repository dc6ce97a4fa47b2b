#include <iostream>

#include "commands/Commands.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Reset.h"
#include "vcs/ops/Status.h"

namespace mvcs::commands {

int cmd_reset(Args& a) {
  CLI::App app{"Move the current branch to REV (default HEAD). --soft moves only the branch, --mixed "
               "(the default) also resets the index, --hard also the work tree. `reset [REV] -- PATH...` "
               "resets only those index entries to REV's.", "reset"};
  std::vector<std::string> positional;
  bool quiet = false, soft = false, mixed = false, hard = false;
  app.add_option("revision", positional, "The commit to reset to (then, without --, paths)");
  app.add_flag("--soft", soft, "Move only the branch: index and work tree stay");
  app.add_flag("--mixed", mixed, "Move the branch and reset the index (the default)");
  app.add_flag("--hard", hard, "Move the branch and reset index and work tree (local changes are lost)");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    if (int(soft) + int(mixed) + int(hard) > 1) throw vcs::Error(vcs::ErrorCode::BadInput, "choose one of --soft, --mixed, --hard");
    std::vector<std::string> paths = a.after_dashdash;
    std::optional<std::string> rev;
    // Without "--", a first word that names no commit but a path is a path (git's rule).
    bool first_is_path = !positional.empty() && a.after_dashdash.empty() && !vcs::names_commit(repo, positional[0]);
    if (!positional.empty()) {
      if (!first_is_path) rev = positional[0];
      paths.insert(paths.begin(), positional.begin() + (first_is_path ? 0 : 1), positional.end());
    }
    if (!paths.empty()) {
      if (soft || hard) throw vcs::Error(vcs::ErrorCode::BadInput, "cannot do a soft or hard reset with paths");
      vcs::reset_paths(repo, rev, repo_paths(repo, paths));
    } else {
      TerminalProgress progress(quiet, progress_choice);
      vcs::ResetMode mode = soft ? vcs::ResetMode::Soft : hard ? vcs::ResetMode::Hard : vcs::ResetMode::Mixed;
      vcs::ResetResult r = vcs::reset(repo, rev.value_or("HEAD"), mode, progress.get());
      if (quiet) return kOk;
      if (mode == vcs::ResetMode::Hard) {
        std::cout << "HEAD is now at " << r.commit.short_hex(7) << " " << r.subject << "\n";
        return kOk;
      }
    }
    if (quiet) return kOk;
    vcs::Status s = vcs::status(repo);
    if (!s.unstaged.empty()) {
      std::cout << "Unstaged changes after reset:\n";
      for (const auto& c : s.unstaged) std::cout << (c.kind == vcs::PathChange::Kind::Deleted ? "D" : "M") << "\t" << c.path << "\n";
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
