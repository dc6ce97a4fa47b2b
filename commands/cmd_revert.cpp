#include <iostream>

#include "commands/ChangeFormat.h"
#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Revert.h"

namespace mvcs::commands {

int cmd_revert(Args& a) {
  CLI::App app{"Make a new commit that undoes REV's changes. A mesh changed since REV gets REV's face "
               "change inverted (its added faces removed, its deleted faces restored); when that cannot "
               "apply cleanly nothing changes and the exit code is 1.", "revert"};
  std::string rev;
  bool quiet = false;
  app.add_option("revision", rev, "The commit to revert")->required();
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    vcs::RevertOptions o;
    o.author = o.committer = current_identity(repo);
    vcs::RevertResult r = vcs::revert(repo, rev, o);
    if (r.commit.nothing_to_commit) {
      if (!quiet) std::cout << "nothing to commit: HEAD already lacks the changes of " << r.reverted.short_hex(7) << "\n";
      return kNo;
    }
    if (quiet) return kOk;
    std::cout << "[" << (r.commit.branch ? *r.commit.branch : "detached HEAD") << " " << r.commit.id.short_hex(7)
              << "] " << r.commit.message.substr(0, r.commit.message.find('\n')) << "\n";
    std::cout << stat_block(r.commit.changes);
    for (const auto& p : r.inverted)
      std::cout << " " << p << ": changed since, so its face change was inverted\n";
    if (!r.inverted.empty())
      std::cout << " (" << r.faces_removed << " faces removed, " << r.faces_restored << " restored)\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
