// Conflicts an artist can see and settle in the file itself (issue 13, item 4).
//
// - with_both_sides(): the merged mesh with both sides of each shown conflict, each
//   conflict one block of faces at the end: the faces the merge took there, then the
//   other side's faces of the region (MergeLabels' *_conflicts), in that side's order. They
//   share the merged mesh's vertices where they sit at exactly the same position (the
//   unchanged rim of the region), else use copies of their own vertices, so deleting
//   either side's faces leaves the other attached to the rest of the mesh. Every face of
//   a shown region is in the OBJ group "mvcs-conflict-N-ours" or "mvcs-conflict-N-theirs".
//   Only OBJ has groups: for other formats use conflict_region() files beside the work file.
// - conflict_region(): theirs' (or ours') faces of conflict N as a mesh of their own, on
//   the vertices they use in first-use order, with that side's file-level fields.
// - conflict_groups(): what of the conflict groups a mesh still has, so that `add` can
//   refuse a file whose conflicts still show both sides.
//
// Inputs: `result` is merge_meshes(base, ours, theirs) for these `ours` and `theirs`
// (its labels index their faces). Pure functions, thread-safe.
#pragma once

#include <string>
#include <vector>

#include "core/Mesh.h"
#include "core/merge/MeshMerge.h"

namespace mvcs::core::merge {

// "mvcs-conflict-N-ours" / "mvcs-conflict-N-theirs".
std::string conflict_group_name(uint32_t number, Side side);

struct BothSides {
  Mesh mesh;
  OursInMerged from_ours;  // ours' elements in `mesh`, for writing it in ours' layout
};

// `shown[n - 1]` says whether conflict n is shown (missing entries: shown).
BothSides with_both_sides(const MergeResult& result, const Mesh& ours, const Mesh& theirs,
                          const std::vector<bool>& shown = {});

Mesh conflict_region(const MergeResult& result, const Mesh& side_mesh, Side side, uint32_t number);

struct ConflictGroup {
  uint32_t number = 0;
  size_t ours_faces = 0, theirs_faces = 0;  // faces in each side's group
  bool both() const { return ours_faces && theirs_faces; }
};
// The conflict groups `mesh` has faces in, by number.
std::vector<ConflictGroup> conflict_groups(const Mesh& mesh);

}  // namespace mvcs::core::merge
