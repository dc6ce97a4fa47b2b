#include <iostream>

#include "commands/ChangeFormat.h"
#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/MergeReport.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/CherryPick.h"

namespace mvcs::commands {
namespace {

void print_commit_line(const vcs::MergeResult& r) {
  std::cout << "[" << (r.branch ? *r.branch : "detached HEAD") << " " << r.commit->short_hex(7) << "] "
            << r.message.substr(0, r.message.find('\n')) << "\n"
            << stat_block(r.changes);
}

}  // namespace

int cmd_cherry_pick(Args& a) {
  CLI::App app{"Apply the changes the given commits made, each as a new commit on HEAD (its author and "
               "message kept). Each is a three-way merge against the commit's parent, meshes region by "
               "region: an edit lands on a mesh changed since wherever it does not collide. Stops on "
               "conflicts (exit 1) as 'mvcs merge' does: 'mvcs resolve' and 'mvcs add' settle them, "
               "'--continue' commits and '--abort' undoes the pick.", "cherry-pick"};
  std::vector<std::string> revs;
  std::string strategy_option;
  bool cont = false, abort = false, quiet = false;
  app.add_option("revisions", revs, "The commits to pick, in order");
  app.add_option("-X,--strategy-option", strategy_option, "ours|theirs: settle mesh and file conflicts with that side")
      ->check(CLI::IsMember({"ours", "theirs"}));
  app.add_flag("--continue", cont, "Commit the pick in progress once every path is settled");
  app.add_flag("--abort", abort, "Undo the pick in progress: HEAD, index and work files as before it");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    if (int(cont) + int(abort) + int(!revs.empty()) != 1)
      throw CLI::ValidationError("give one or more REVs, or --continue, or --abort");
    auto repo = open_here();
    if (abort) {
      vcs::abort_merge(repo);
      return kOk;
    }
    vcs::MergeOptions o;
    if (!strategy_option.empty())
      o.favour = strategy_option == "ours" ? core::merge::Side::Ours : core::merge::Side::Theirs;
    o.author = o.committer = identity_if_known(repo);
    if (cont) {
      vcs::MergeResult r = vcs::continue_merge(repo, o);
      if (!quiet) print_commit_line(r);
      return kOk;
    }
    TerminalProgress progress(quiet, progress_choice);
    vcs::CherryPickResult result = vcs::cherry_pick(repo, revs, o, progress.get());
    for (const vcs::PickResult& p : result.picks) {
      const vcs::MergeResult& r = p.merged;
      print_merge_paths(r, quiet);
      if (r.kind == vcs::MergeResult::Kind::Merged) {
        if (!quiet) print_commit_line(r);
      } else if (r.kind == vcs::MergeResult::Kind::UpToDate) {
        std::cout << "The previous cherry-pick is now empty: HEAD already has the changes of "
                  << p.picked.short_hex(7) << " (" << p.subject << ").\n";
      } else {
        std::cerr << "mvcs: could not apply " << p.picked.short_hex(7) << "... " << p.subject << "\n"
                  << "hint: After resolving the conflicts ('mvcs resolve PATH --ours|--theirs|--conflict N=SIDE',\n"
                  << "hint: or edit and 'mvcs add PATH'), run 'mvcs cherry-pick --continue'.\n"
                  << "hint: To abort and get back to the state before it, run 'mvcs cherry-pick --abort'.\n";
      }
    }
    if (!result.remaining.empty()) {
      std::cerr << "hint: not picked yet:";
      for (const auto& id : result.remaining) std::cerr << " " << id.short_hex(7);
      std::cerr << "\n";
    }
    return result.stopped() ? kNo : kOk;
  });
}

}  // namespace mvcs::commands
