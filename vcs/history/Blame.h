// `mvcs blame PATH [REV]`: for each face of the mesh at REV, the commit that last added it.
//
// "Last added" is the thesis's face identity taken over time: the commit that made the
// exact face (its record key, objects/MeshRecords.h) present again after the last
// version in which it was absent. It is computed by walking the path's stored deltas
// along first-parent history (vcs/history/MeshHistory.h), oldest first, counting each key's
// copies: a commit that takes a key from zero copies to some becomes its origin; one that
// removes its last copy forgets it. A merge's delta is against its first parent; the
// faces it brings from another parent that that parent's version has keep the origin
// that parent's history gives them (so a merged branch's work is blamed on the commits
// that made it, not on the merge). Nothing is diffed or matched. Identical duplicate
// faces share one origin. Renames are followed (vcs/history/RenameDetection.h): when the path's
// first version renamed another mesh, that mesh's history comes first, and the step
// between the two versions is computed from the two meshes.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/Mesh.h"
#include "core/geometry/Box.h"
#include "objects/Commit.h"
#include "objects/ObjectId.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct BlameCommit {
  objects::ObjectId id;
  objects::Commit commit;
  size_t step = 0;   // position among the changing commits walked (0: the oldest)
  size_t faces = 0;  // faces of the blamed version it added
  core::geometry::Box box;  // of those faces' corners (input units)
};

struct Blame {
  std::string path;
  objects::ObjectId revision;                 // the commit blamed at
  std::shared_ptr<const core::Mesh> mesh;     // the mesh at `revision`
  std::vector<uint32_t> face_commit;          // per face of `mesh`: index into `commits`
  std::vector<BlameCommit> commits;           // the commits that own faces, oldest first
  size_t history_steps = 0;                   // commits that changed the path (or its older names)
};

// Raises Error(BadRevision) for a bad REV, Error(NotFound) when PATH is no mesh at REV.
Blame blame(Repository& repo, const std::string& path, const std::string& revision = "HEAD");

}  // namespace mvcs::vcs
