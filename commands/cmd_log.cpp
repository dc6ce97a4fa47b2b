#include <iostream>

#include "commands/CommitFormat.h"
#include "commands/Commands.h"
#include "commands/LogGraph.h"
#include "commands/UserPaths.h"
#include "vcs/ops/Branches.h"
#include "vcs/base/Error.h"
#include "vcs/history/Log.h"
#include "commands/SummaryLog.h"

namespace mvcs::commands {

int cmd_log(Args& a) {
  CLI::App app{"Show commits reachable from REV (default HEAD), newest first. With -- PATH, only "
               "commits that change PATH.", "log"};
  vcs::LogOptions o;
  bool quiet = false, oneline = false, graph = false, stat = false, json = false;
  std::string rev = "HEAD";
  app.add_option("revision", rev, "Where to start (branch, tag, id, HEAD~2, ...)");
  app.add_flag("--oneline", oneline, "One line per commit: short id and subject");
  app.add_flag("--graph", graph, "Draw the history graph beside the commits");
  app.add_option("-n,--max-count", o.max_count, "Show at most N commits");
  app.add_flag("--stat", stat, "Per path, faces replaced or added and removed (by exact identity)");
  app.add_flag("--first-parent", o.first_parent, "Follow only the first parent of merges");
  app.add_flag("--follow", o.follow, "With -- PATH: continue past renames of the file");
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  std::string summarize, touching;
  app.add_option("--summarize", summarize, "Show the path's history as N steps (3DFlow; default 8)")->expected(0, 1);
  app.add_option("--touching", touching, "Only commits (or steps) changing faces within R of X,Y,Z: X,Y,Z[:R]");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    o.revision = rev;
    if (a.after_dashdash.size() > 1) throw vcs::Error(vcs::ErrorCode::BadInput, "log takes one path after --");
    if (!a.after_dashdash.empty()) o.path = repo_paths(repo, a.after_dashdash)[0];
    if (o.follow && !o.path) throw vcs::Error(vcs::ErrorCode::BadInput, "--follow requires exactly one path (log --follow -- PATH)");
    if (app.count("--summarize") || !touching.empty())
      return summarized_log(repo, rev, o.path.value_or(""), app.count("--summarize") ? std::optional(summary_steps(summarize)) : std::nullopt,
                            touching, quiet);
    o.with_changes = stat || json;
    auto entries = vcs::log(repo, o);
    if (json) {
      JsonWriter w;
      w.begin_array();
      for (const auto& e : entries) write_commit(w, e, true);
      w.end_array();
      std::cout << w.str() << "\n";
      return kOk;
    }
    if (quiet) return kOk;
    Decorations d = vcs::ref_decorations(repo);
    LogGraph g;
    for (size_t i = 0; i < entries.size(); ++i) {
      const auto& e = entries[i];
      GraphRow row;
      if (graph) row = g.next(e.id, e.commit.parents);
      for (const auto& l : row.before) std::cout << l << "\n";
      if (oneline) {
        print_oneline(std::cout, e, d, row.prefix);
        if (stat && !e.changes.empty()) print_stat(std::cout, e.changes, row.continuation);
      } else {
        if (i && !graph) std::cout << "\n";
        print_commit(std::cout, e, d, row.prefix, row.continuation, stat);
        if (graph && i + 1 < entries.size()) std::cout << row.continuation << "\n";
      }
      for (const auto& l : row.after) std::cout << l << "\n";
    }
    return kOk;
  });
}

}  // namespace mvcs::commands
