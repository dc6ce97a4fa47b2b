#include <iostream>

#include "commands/Commands.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Lint.h"

namespace mvcs::commands {
namespace {

template <class T, class F>
std::string examples(const std::vector<T>& v, size_t total, F show) {
  std::string s = " (e.g. ";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + show(v[i]);
  return s + (total > v.size() ? ", ...)" : ")");
}

}  // namespace

int cmd_lint(Args& a) {
  CLI::App app{"Check meshes for NaN coordinates (an error: exit 1), non-manifold edges, degenerate faces "
               "and unreferenced vertices (warnings). Plumbing for the pre-commit sample hook.", "lint"};
  std::vector<std::string> paths;
  vcs::LintOptions o;
  bool quiet = false;
  app.add_option("paths", paths, "Mesh files or directories (default: every tracked mesh)");
  app.add_flag("--cached", o.cached, "Check the staged versions instead of the work files");
  app.add_flag("--changed", o.changed_only, "With --cached: only meshes whose staged version differs from HEAD's");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    for (const auto& p : a.after_dashdash) paths.push_back(p);
    if (o.changed_only && !o.cached) throw vcs::Error(vcs::ErrorCode::BadInput, "--changed goes with --cached");
    bool failed = false;
    auto vertex = [](uint32_t v) { return "vertex " + std::to_string(v); };
    auto face = [](uint32_t f) { return "face " + std::to_string(f); };
    auto edge = [](const std::pair<uint32_t, uint32_t>& e) { return std::to_string(e.first) + "-" + std::to_string(e.second); };
    for (const auto& f : vcs::lint(repo, repo_paths(repo, paths), o)) {
      const auto& r = f.report;
      if (!f.unreadable.empty()) {
        failed = true;
        std::cerr << f.path << ": error: does not parse: " << f.unreadable << "\n";
        continue;
      }
      if (r.has_errors()) {
        failed = true;
        std::cerr << f.path << ": error: " << r.nan_vertices << " vertices with NaN coordinates"
                  << examples(r.nan_examples, r.nan_vertices, vertex) << "\n";
      }
      if (quiet) continue;
      if (r.nonmanifold_edges)
        std::cout << f.path << ": warning: " << r.nonmanifold_edges << " non-manifold edges (more than two faces)"
                  << examples(r.nonmanifold_examples, r.nonmanifold_edges, edge) << "\n";
      if (r.degenerate_faces)
        std::cout << f.path << ": warning: " << r.degenerate_faces << " degenerate faces (repeated vertices or zero area)"
                  << examples(r.degenerate_examples, r.degenerate_faces, face) << "\n";
      if (r.unreferenced_vertices)
        std::cout << f.path << ": warning: " << r.unreferenced_vertices << " unreferenced vertices"
                  << examples(r.unreferenced_examples, r.unreferenced_vertices, vertex) << "\n";
      if (r.clean()) std::cout << f.path << ": ok (" << f.faces << " faces, " << f.vertices << " vertices)\n";
    }
    return failed ? kNo : kOk;
  });
}

}  // namespace mvcs::commands
