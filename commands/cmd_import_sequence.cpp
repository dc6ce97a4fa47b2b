#include <iostream>

#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/TerminalProgress.h"
#include "commands/UserPaths.h"
#include "vcs/ops/ImportSequence.h"

namespace mvcs::commands {

int cmd_import_sequence(Args& a) {
  CLI::App app{"Commit a recorded modelling session (DIR/steps.jsonl and its snapshots): one commit per "
               "step that changes the mesh, carrying the operations since the previous one.",
               "import-sequence"};
  std::string dir, path, branch, onto;
  bool quiet = false;
  app.add_option("dir", dir, "The session's folder")->required();
  app.add_option("--path", path, "Repo path of the mesh (default: the folder's name with the snapshots' extension)");
  app.add_option("--branch", branch,
                 "Create this branch for the session (one workflow to compare), leaving HEAD, the index and "
                 "the work tree as they are");
  app.add_option("--onto", onto, "The branch's start (default: a root commit of its own)")->needs("--branch");
  ProgressChoice progress_choice;
  add_progress_options(app, progress_choice);
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    vcs::ImportOptions o;
    o.dir = dir;
    if (!path.empty()) o.path = repo_paths(repo, {path})[0];
    o.author = o.committer = current_identity(repo);
    if (!branch.empty()) o.branch = branch;
    if (!onto.empty()) o.onto = onto;
    TerminalProgress progress(quiet, progress_choice);
    auto r = vcs::import_sequence(repo, o, progress.get());
    if (!quiet)
      std::cout << "imported " << r.operations << " operations into " << r.commits.size() << " commits of "
                << r.path << " (" << r.mesh_commits << " change the mesh)"
                << (branch.empty() ? std::string() : " on branch " + branch) << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
