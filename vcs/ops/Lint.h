// `mvcs lint [--cached] [PATHS]`: core/MeshLint.h over a repository's meshes, and the
// faces halfedge-based tools would reject (core/halfedge/RejectedFaces.h).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/MeshLint.h"
#include "core/halfedge/RejectedFaces.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct LintOptions {
  bool cached = false;        // the staged versions (the index), not the work files
  bool changed_only = false;  // with cached: only paths whose staged entry differs from HEAD's
  core::LintOptions mesh;
};

struct FileLint {
  std::string path;
  size_t faces = 0, vertices = 0;
  core::LintReport report;
  std::vector<core::halfedge::RejectedFace> rejected;  // every one, in face order
  std::string unreadable;  // a work file that does not parse: why (no report then)

  // Errors: the file does not parse, or has NaN coordinates. Warnings: the rest.
  bool has_errors() const { return !unreadable.empty() || report.has_errors(); }
  bool has_warnings() const {
    return report.nonmanifold_edges || report.degenerate_faces || report.unreferenced_vertices || !rejected.empty();
  }
};

// Lints the meshes at or below each repo path ("" or none: every tracked mesh; with
// cached, every staged mesh). Work-tree paths may be untracked. Raises Error(NotFound)
// for a path that names no mesh.
std::vector<FileLint> lint(Repository& repo, const std::vector<std::string>& paths, const LintOptions& options);

// Lints mesh files without a repository (`mvcs lint FILE...` anywhere, e.g. in a git
// hook): each file as given, each directory's mesh files below it (by extension, sorted).
// FileLint::path is the path as given (a directory's files joined to it). A file that
// does not parse is reported as unreadable; Error(NotFound) for a path that does not
// exist or a directory holding no mesh.
std::vector<FileLint> lint_files(const std::vector<std::filesystem::path>& paths, const core::LintOptions& options);

}  // namespace mvcs::vcs
