// `mvcs diff`: which paths differ between two sides (work tree, index, commits), with
// each mesh pair matched element by element (core/matching).
//
// The sides follow git diff:
//  - work tree vs index (no revision),
//  - index vs a commit (`--cached [REV]`, REV defaulting to HEAD),
//  - work tree vs a commit (one revision),
//  - commit vs commit (two revisions, or A..B).
// Only tracked paths are compared, as in git: untracked work files are not listed.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "core/Mesh.h"
#include "core/matching/MeshDiff.h"
#include "objects/ObjectId.h"
#include "vcs/history/PathChange.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct DiffSide {
  enum class Kind { WorkTree, Index, Commit, Empty };  // Empty: no files (a root commit's parent)
  Kind kind = Kind::WorkTree;
  std::string revision;  // for Commit
};

struct DiffRequest {
  DiffSide old_side{DiffSide::Kind::Index, {}};
  DiffSide new_side{DiffSide::Kind::WorkTree, {}};
  std::vector<std::string> paths;  // specs as vcs/worktree/PathSpec.h matches them; empty: all
  core::matching::MatchOptions matching;
  // Geometry and topology only (core::matching::DiffOptions): a mesh whose diff is then
  // empty (attributes, formatting or element order changed) is not listed.
  bool ignore_attributes = false;
};

// One side of one path.
struct DiffFile {
  bool mesh = false;
  std::shared_ptr<const core::Mesh> mesh_data;  // meshes
  std::string bytes;                            // blobs
  objects::ObjectId content;                    // mesh content id or blob id
};

struct PathDiff {
  std::string path;
  PathChange::Kind kind = PathChange::Kind::Modified;
  std::string from;  // Renamed: the path it had on the old side (old_file is that file)
  std::optional<DiffFile> old_file, new_file;
  // Both sides meshes: the matched diff. One side a mesh: every face added or deleted.
  std::optional<core::matching::MeshDiff> mesh_diff;
  std::string unreadable;  // a work-tree mesh that does not parse: why
  // Both sides one mesh by value in files with different bytes (vcs/history/PathChange.h);
  // mesh_diff then matches every element.
  SameMesh same_mesh = SameMesh::No;
};

// The differing paths, in path order. Between two stored sides (index, commits), a path
// added that was renamed from one deleted (vcs/history/RenameDetection.h, as status and
// log pair them) is one Renamed diff at the new path: the mesh diff across the rename. The region counts pass over normals and texcoords
// within the repository's merge tolerance (vcs/repo/MergeTolerance.h). Raises Error(BadRevision) for revisions that name
// no commit, Error(NotFound) for a path limit that matches nothing on either side.
// Reads only; the repository is unchanged.
std::vector<PathDiff> diff(Repository& repo, const DiffRequest& request, Progress* progress = nullptr);

}  // namespace mvcs::vcs
