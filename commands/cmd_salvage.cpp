#include <iostream>

#include "commands/Commands.h"
#include "commands/TerminalProgress.h"
#include "vcs/ops/Salvage.h"
#include "vcs/repo/Repository.h"

namespace mvcs::commands {

int cmd_salvage(Args& a) {
  CLI::App app{"Copy every readable, verified object and every ref whose history is whole out of this "
               "repository's store into a new bare repository DEST (for a store fsck reports damaged). "
               "Exit 1 when something could not be copied.", "salvage"};
  std::string dest;
  bool quiet = false;
  app.add_option("dest", dest, "The new bare repository")->required();
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    TerminalProgress progress(quiet, progress_choice);
    vcs::SalvageResult r = vcs::salvage(vcs::Repository::find_store(std::filesystem::current_path()), dest,
                                        progress.get());
    for (const auto& u : r.unreadable) std::cout << "could not be read: " << u << "\n";
    for (const auto& l : r.refs_lost) std::cout << "ref not restored: " << l << "\n";
    if (!quiet)
      std::cout << r.objects_copied << " objects copied, " << r.refs_restored.size() << " refs restored into " << dest
                << (r.lost() ? "; some history is lost" : "; nothing was lost") << "\n"
                << "next: mvcs clone " << dest << " DIR (then 'mvcs gc' there places keyframes again)\n";
    return r.lost() ? kNo : kOk;
  });
}

}  // namespace mvcs::commands
