// The work files of a mesh path left with conflicts (issue 13, item 4), so that an artist
// sees both sides where they differ:
// - OBJ: the work file holds the merge so far with both sides of each pending conflict,
//   ours' faces in group mvcs-conflict-N-ours and theirs' in mvcs-conflict-N-theirs
//   (core/merge/ConflictSides.h), in ours' layout.
// - PLY, OFF, STL (no groups): the work file holds the merge so far with ours in each
//   pending conflict, and theirs' region of conflict N is written to
//   conflict_file_path(path, N) (vcs/store/MergeState.h).
// `merged` is merge_meshes(base, ours, theirs) with every pending conflict taken from
// ours; `pending[n - 1]` says whether conflict n still waits for a choice.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/Mesh.h"
#include "core/merge/MeshMerge.h"
#include "objects/ObjectId.h"
#include "vcs/store/MeshChain.h"

namespace mvcs::vcs {

struct ConflictedFiles {
  std::string work;                                        // the work file's bytes
  std::vector<std::pair<std::string, std::string>> sides;  // conflict files: (repo path, bytes)
};

ConflictedFiles conflicted_files(MeshChain& chain, const core::merge::MergeResult& merged, const std::string& path,
                                 const objects::ObjectId& ours_delta, const core::Mesh& ours,
                                 const core::Mesh& theirs, const std::vector<bool>& pending);

}  // namespace mvcs::vcs
