#include <iostream>

#include "commands/CommitFormat.h"
#include "commands/Commands.h"
#include "commands/Identity.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Branches.h"
#include "vcs/history/Log.h"

namespace mvcs::commands {

int cmd_show(Args& a) {
  CLI::App app{"Show a commit (default HEAD): its header, message and per-path face counts.", "show"};
  std::string rev = "HEAD";
  bool quiet = false, json = false;
  app.add_option("revision", rev, "The commit to show");
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    vcs::LogOptions o;
    o.revision = rev;
    o.max_count = 1;
    o.with_changes = true;
    auto entries = vcs::log(repo, o);
    if (json) {
      JsonWriter w;
      write_commit(w, entries.at(0), true);
      std::cout << w.str() << "\n";
      return kOk;
    }
    if (!quiet) print_commit(std::cout, entries.at(0), vcs::ref_decorations(repo), "", "", true);
    return kOk;
  });
}

}  // namespace mvcs::commands
