#include <algorithm>
#include <filesystem>
#include <iostream>
#include <limits>

#include "commands/Commands.h"
#include "commands/JsonWriter.h"
#include "commands/UserPaths.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Lint.h"

namespace mvcs::commands {
namespace {

using core::halfedge::Rejection;
using core::halfedge::RejectedFace;

// " (e.g. A, B, ...)" from the first `limit` of `v`, `total` offenders in all.
template <class T, class F>
std::string examples(const std::vector<T>& v, size_t total, F show, size_t limit) {
  std::string s = " (e.g. ";
  size_t n = std::min(v.size(), limit);
  for (size_t i = 0; i < n; ++i) s += (i ? ", " : "") + show(v[i]);
  return s + (total > n ? ", ...)" : ")");
}

std::string edge_text(uint32_t a, uint32_t b) { return std::to_string(a) + "-" + std::to_string(b); }

std::string rejection_text(const RejectedFace& r) {
  std::string face = "face " + std::to_string(r.face) + ": ";
  std::string neighbour = r.neighbour ? std::to_string(*r.neighbour) : "?";
  switch (r.reason) {
    case Rejection::too_few_corners: return face + "fewer than three corners";
    case Rejection::repeated_vertex: return face + "repeats vertex " + std::to_string(r.vertex);
    case Rejection::inconsistent_winding:
      return face + "wound against face " + neighbour + " on edge " + edge_text(r.edge[0], r.edge[1]);
    case Rejection::nonmanifold_edge:
      return face + "third face on edge " + edge_text(r.edge[0], r.edge[1]) + " (with face " + neighbour + ")";
    case Rejection::bowtie_vertex: return face + "bowtie vertex " + std::to_string(r.vertex);
  }
  return face + core::halfedge::rejection_name(r.reason);
}

void print_file(const vcs::FileLint& f, bool quiet, size_t limit) {
  const auto& r = f.report;
  if (!f.unreadable.empty()) {
    std::cerr << f.path << ": error: does not parse: " << f.unreadable << "\n";
    return;
  }
  auto vertex = [](uint32_t v) { return "vertex " + std::to_string(v); };
  auto face = [](uint32_t x) { return "face " + std::to_string(x); };
  auto edge = [](const std::pair<uint32_t, uint32_t>& e) { return edge_text(e.first, e.second); };
  if (r.has_errors())
    std::cerr << f.path << ": error: " << r.nan_vertices << " vertices with NaN coordinates"
              << examples(r.nan_examples, r.nan_vertices, vertex, limit) << "\n";
  if (quiet) return;
  if (r.nonmanifold_edges)
    std::cout << f.path << ": warning: " << r.nonmanifold_edges << " non-manifold edges (more than two faces)"
              << examples(r.nonmanifold_examples, r.nonmanifold_edges, edge, limit) << "\n";
  if (r.degenerate_faces)
    std::cout << f.path << ": warning: " << r.degenerate_faces << " degenerate faces (repeated vertices or zero area)"
              << examples(r.degenerate_examples, r.degenerate_faces, face, limit) << "\n";
  if (r.unreferenced_vertices)
    std::cout << f.path << ": warning: " << r.unreferenced_vertices << " unreferenced vertices"
              << examples(r.unreferenced_examples, r.unreferenced_vertices, vertex, limit) << "\n";
  if (!f.rejected.empty())
    std::cout << f.path << ": warning: " << f.rejected.size() << " faces that halfedge-based tools will reject or split"
              << examples(f.rejected, f.rejected.size(), rejection_text, limit) << "\n";
  if (!f.has_errors() && !f.has_warnings())
    std::cout << f.path << ": ok (" << f.faces << " faces, " << f.vertices << " vertices)\n";
}

// One finding of docs/json.md's `mvcs lint --json`: check, severity, count, then the
// offenders under `list_key`, written by `list`.
template <class List>
void finding(JsonWriter& w, const char* check, const char* severity, size_t count, const char* list_key,
             const List& list) {
  if (!count) return;
  w.begin_object().field("check", check).field("severity", severity).field("count", uint64_t(count));
  w.key(list_key).begin_array();
  list();
  w.end_array().end_object();
}

void write_file_json(JsonWriter& w, const vcs::FileLint& f) {
  w.begin_object();
  w.path_field("path", f.path);
  if (!f.unreadable.empty()) {
    w.field("unreadable", f.unreadable).end_object();
    return;
  }
  const auto& r = f.report;
  w.field("faces", uint64_t(f.faces)).field("vertices", uint64_t(f.vertices)).key("findings").begin_array();
  auto indices = [&](const std::vector<uint32_t>& v) {
    return [&w, &v] {
      for (uint32_t i : v) w.value(uint64_t(i));
    };
  };
  finding(w, "nan_vertices", "error", r.nan_vertices, "vertices", indices(r.nan_examples));
  finding(w, "nonmanifold_edges", "warning", r.nonmanifold_edges, "edges", [&] {
    for (const auto& [a, b] : r.nonmanifold_examples) w.begin_array().value(uint64_t(a)).value(uint64_t(b)).end_array();
  });
  finding(w, "degenerate_faces", "warning", r.degenerate_faces, "faces", indices(r.degenerate_examples));
  finding(w, "unreferenced_vertices", "warning", r.unreferenced_vertices, "vertices", indices(r.unreferenced_examples));
  finding(w, "halfedge_rejected_faces", "warning", f.rejected.size(), "faces", [&] {
    for (const RejectedFace& x : f.rejected) {
      w.begin_object().field("face", uint64_t(x.face)).field("reason", core::halfedge::rejection_name(x.reason));
      if (x.reason == Rejection::bowtie_vertex || x.reason == Rejection::repeated_vertex)
        w.field("vertex", uint64_t(x.vertex));
      if (x.reason == Rejection::inconsistent_winding || x.reason == Rejection::nonmanifold_edge) {
        w.key("edge").begin_array().value(uint64_t(x.edge[0])).value(uint64_t(x.edge[1])).end_array();
        w.key("neighbour");
        x.neighbour ? w.value(uint64_t(*x.neighbour)) : w.null();
      }
      w.end_object();
    }
  });
  w.end_array().end_object();
}

bool inside_repository() {
  try {
    vcs::Repository::find_store(std::filesystem::current_path());
    return true;
  } catch (const vcs::Error& e) {
    if (e.code() != vcs::ErrorCode::NotARepository) throw;
    return false;
  }
}

}  // namespace

int cmd_lint(Args& a) {
  CLI::App app{"Check meshes for NaN coordinates (an error: exit 1), non-manifold edges, degenerate faces, "
               "unreferenced vertices and faces that halfedge-based tools (OpenMesh and most DCC tools) will "
               "reject or split: bowtie vertices, inconsistently wound neighbours (warnings: exit 0 unless "
               "--strict). Plumbing for the pre-commit sample hook.", "lint"};
  std::vector<std::string> paths;
  vcs::LintOptions o;
  bool quiet = false, strict = false, json = false;
  app.add_option("paths", paths, "Mesh files or directories (default: every tracked mesh); outside a repository, any mesh files");
  app.add_flag("--cached", o.cached, "Check the staged versions instead of the work files");
  app.add_flag("--changed", o.changed_only, "With --cached: only meshes whose staged version differs from HEAD's");
  app.add_flag("--strict", strict, "Exit 1 on warnings too");
  app.add_flag("--json", json, "Print every finding, machine-readable (docs/json.md)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    for (const auto& p : a.after_dashdash) paths.push_back(p);
    if (o.changed_only && !o.cached) throw vcs::Error(vcs::ErrorCode::BadInput, "--changed goes with --cached");
    size_t shown = o.mesh.max_examples;
    if (json) o.mesh.max_examples = std::numeric_limits<size_t>::max();  // every offender
    // Outside a repository, named files are linted as they are (a git hook's use).
    auto findings = [&] {
      if (!o.cached && !paths.empty() && !inside_repository())
        return vcs::lint_files(std::vector<std::filesystem::path>(paths.begin(), paths.end()), o.mesh);
      auto repo = open_here();
      return vcs::lint(repo, repo_paths(repo, paths), o);
    }();
    bool errors = false, warnings = false;
    JsonWriter w;
    w.begin_object().key("files").begin_array();
    for (const auto& f : findings) {
      errors |= f.has_errors();
      warnings |= f.has_warnings();
      if (json) write_file_json(w, f);
      else print_file(f, quiet, shown);
    }
    w.end_array().end_object();
    if (json) std::cout << w.str() << "\n";
    return errors || (strict && warnings) ? kNo : kOk;
  });
}

}  // namespace mvcs::commands
