#include <iostream>

#include "commands/Commands.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Fsck.h"

namespace mvcs::commands {

int cmd_fsck(Args& a) {
  CLI::App app{"Verify the repository: decode and re-hash every reachable object, rebuild every "
               "mesh version from its deltas, check keyframes and refs. Exit 1 on any problem.", "fsck"};
  bool quiet = false;
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    TerminalProgress progress(quiet, progress_choice);
    vcs::FsckReport r;
    try {
      auto repo = open_here_any();
      r = vcs::fsck(repo, progress.get());
    } catch (const vcs::StorageError& e) {  // a store too damaged to open is fsck's answer, not an error
      r = vcs::damaged_store_report(e);
    }
    for (const auto& p : r.problems) std::cout << "error: " << p << "\n";
    if (!quiet)
      std::cout << "checked " << r.objects << " objects, " << r.mesh_versions << " mesh versions, " << r.keyframes
                << " keyframes, " << r.refs << " refs; " << r.dangling << " unreachable objects"
                << (r.problems.empty() ? "; no problems\n" : "; " + std::to_string(r.problems.size()) + " problems\n");
    return r.problems.empty() ? kOk : kNo;
  });
}

}  // namespace mvcs::commands
