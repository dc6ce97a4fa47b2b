#include <ctime>
#include <iostream>

#include "commands/ChangeFormat.h"
#include "commands/CommitFormat.h"
#include "commands/Commands.h"
#include "commands/DashCount.h"
#include "commands/DateArgument.h"
#include "commands/LogFormat.h"
#include "commands/LogGraph.h"
#include "commands/PathDiffFormat.h"
#include "commands/SummaryLog.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/history/Diff.h"
#include "vcs/history/Log.h"
#include "vcs/ops/Branches.h"

namespace mvcs::commands {

namespace {

// `log -p`: each path the commit changed against its first parent, as `diff A B` sees it.
// Merges show none, as in git.
void print_commit_patch(std::ostream& out, vcs::Repository& repo, const vcs::LogEntry& e,
                        const std::vector<std::string>& paths, const std::string& prefix) {
  if (e.commit.parents.size() > 1) return;
  vcs::DiffRequest req;
  using K = vcs::DiffSide::Kind;
  req.old_side = e.commit.parents.empty() ? vcs::DiffSide{K::Empty, {}} : vcs::DiffSide{K::Commit, e.commit.parents[0].hex()};
  req.new_side = {K::Commit, e.id.hex()};
  req.paths = paths;
  for (const auto& d : vcs::diff(repo, req)) print_patch(out, d, prefix);
}

}  // namespace

int cmd_log(Args& given) {
  DashCountArgs expanded(given);
  Args& a = expanded.args();
  CLI::App app{"Show commits reachable from REV (default HEAD), newest first: REV..REV2 (in REV2, not REV), "
               "A...B (in either, not both), ^REV (not in REV). With -- PATH... (files, directories or "
               "globs like '*.png'), only commits that change them.", "log"};
  vcs::LogOptions o;
  bool quiet = false, oneline = false, graph = false, stat = false, json = false, patch = false, no_decorate = false,
       decorate = false;
  std::vector<std::string> revisions;
  std::string pretty, format, since, until, author, grep;
  app.add_option("revision", revisions, "Where to start (branch, tag, id, HEAD~2, A..B, A...B, ^A, ...)");
  app.add_flag("--oneline", oneline, "One line per commit: short id and subject");
  app.add_option("--pretty", pretty, "oneline, short, medium (default), full, format:F or tformat:F")->expected(0, 1);
  app.add_option("--format", format, "A format of placeholders: %H %h %an %ae %ad %ar %s %d %b %n ... (git's)");
  app.add_flag("--graph", graph, "Draw the history graph beside the commits");
  app.add_option("-n,--max-count", o.max_count, "Show at most N commits (also -N, as log -5)");
  app.add_flag("--stat", stat, "Per path, faces replaced or added and removed (by exact identity)");
  app.add_flag("-p,-u,--patch", patch, "Per commit, each changed path: the mesh diff's summary, or for other "
                                       "files \"Binary files ... differ\"");
  app.add_flag("--first-parent", o.first_parent, "Follow only the first parent of merges");
  app.add_flag("--follow", o.follow, "With -- PATH: continue past renames of the file");
  app.add_option("--author", author, "Only commits whose author (\"Name <email>\") matches this regular expression");
  app.add_option("--grep", grep, "Only commits whose message matches this regular expression");
  app.add_flag("-i,--regexp-ignore-case", o.ignore_case, "--author and --grep ignore case");
  app.add_option("--since,--after", since, "Only commits made at or after DATE (\"2 weeks ago\", 2026-12-01, @SECONDS)");
  app.add_option("--until,--before", until, "Only commits made at or before DATE");
  app.add_flag("--decorate", decorate, "Show branch, tag and remote-tracking names beside commits (the default)");
  app.add_flag("--no-decorate", no_decorate, "Show no names beside commits");
  app.add_flag("--json", json, "Print the machine-readable form (docs/json.md)");
  std::string summarize, touching;
  app.add_option("--summarize", summarize, "Show the path's history as N steps (3DFlow; default 8)")->expected(0, 1);
  app.add_option("--touching", touching, "Only commits (or steps) changing faces within R of X,Y,Z: X,Y,Z[:R]; "
                                         "in any of the formats above");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here_any();
    const int64_t now = int64_t(std::time(nullptr));
    if (!revisions.empty()) o.revisions = revisions;
    o.paths = repo_paths(repo, a.after_dashdash);
    if (o.follow && o.paths.size() != 1)
      throw vcs::Error(vcs::ErrorCode::BadInput, "--follow requires exactly one path (log --follow -- PATH)");
    if (app.count("--author")) o.author = author;
    if (app.count("--grep")) o.grep = grep;
    if (app.count("--since")) o.since = parse_date_argument(since, now);
    if (app.count("--until")) o.until = parse_date_argument(until, now);
    LogFormat f = app.count("--format") ? parse_pretty(format.find('%') == std::string::npos ? format : "tformat:" + format)
                  : app.count("--pretty") ? parse_pretty(pretty)
                  : oneline ? parse_pretty("oneline") : LogFormat{};
    const std::string& rev = o.revisions.at(0);
    const std::string one_path = o.paths.size() == 1 ? o.paths[0] : "";
    if (app.count("--summarize"))
      return summarized_log(repo, rev, one_path, summary_steps(summarize), touching, quiet);
    if (!touching.empty()) o.only = touching_commits(repo, rev, one_path, touching);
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
    const Decorations d = no_decorate ? Decorations{} : vcs::ref_decorations(repo);
    const bool line_style = f.style == LogFormat::Style::Oneline || f.style == LogFormat::Style::Custom;
    LogGraph g;
    bool mesh_counted = false;
    for (size_t i = 0; i < entries.size(); ++i) {
      const auto& e = entries[i];
      GraphRow row;
      if (graph) row = g.next(e.id, e.commit.parents);
      for (const auto& l : row.before) std::cout << l << "\n";
      if (!line_style && i && !graph) std::cout << "\n";
      if (f.style == LogFormat::Style::Custom && !f.terminator && i) std::cout << "\n";
      print_entry(std::cout, e, d, f, now, row.prefix, row.continuation);
      const bool shows_stat = stat && !e.changes.empty();
      // git: a blank line between the commit and its stat or patch, but under --oneline.
      if ((shows_stat || patch) && f.style != LogFormat::Style::Oneline) std::cout << row.continuation << "\n";
      if (shows_stat) print_stat(std::cout, e.changes, row.continuation, false);
      mesh_counted = mesh_counted || (shows_stat && any_mesh(e.changes));
      if (patch) print_commit_patch(std::cout, repo, e, o.follow ? std::vector<std::string>{} : o.paths, row.continuation);
      if (graph && !line_style && i + 1 < entries.size()) std::cout << row.continuation << "\n";
      for (const auto& l : row.after) std::cout << l << "\n";
    }
    if (mesh_counted) std::cout << "\n " << kExactIdentityNote << "\n";
    return kOk;
  });
}

}  // namespace mvcs::commands
