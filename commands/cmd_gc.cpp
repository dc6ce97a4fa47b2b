#include <iostream>

#include "commands/Commands.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Gc.h"

namespace mvcs::commands {

int cmd_gc(Args& a) {
  CLI::App app{"Drop unreachable objects, refresh mesh keyframes, pack small objects and reflogs, recompress, and compact the store.", "gc"};
  bool quiet = false;
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    TerminalProgress progress(quiet, progress_choice);
    vcs::GcReport r = vcs::gc(repo, progress.get());
    if (!quiet)
      std::cout << "kept " << r.objects_kept << " objects, removed " << r.objects_removed << "; keyframes +"
                << r.keyframes_written << " -" << r.keyframes_removed << "; objects " << r.bytes_before << " -> "
                << r.bytes_after << " bytes" << (r.compacted ? "; store compacted" : "; store in use, not compacted")
                << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
