// A two-way mesh diff (thesis ch. 4.5.2): the matching of two meshes turned into the
// edits that take `a` to `b`.
//
// - Unmatched vertices and faces of `a` are deleted, those of `b` added.
// - A matched vertex whose position changed is moved; `distance` is in the input's units.
// - A matched face whose corners are not matched, in cyclic order, to its partner's
//   corners changed its adjacency: it is listed as deleted and added as well as matched.
//   A face whose own corners match in order is unchanged even if a neighbour is gone.
// - A matched vertex whose column values (colours, PLY normals, other properties)
//   changed has changed attributes; a matched face whose texture coordinates, normals,
//   column values (colours, ...), material, group, object or smoothing group changed has
//   changed attributes. Both by value, as core/matching/ElementChange.h compares them
//   (-0 equals 0; only columns both meshes have).
// - DiffOptions: `tolerance` lets the region count pass over normals and texcoords that
//   moved less than it (an exporter's rounding), while the lists above stay exact;
//   `ignore_attributes` reports geometry and topology only (like `git diff -w`): no
//   vertex or face has changed attributes, and attribute changes make no region.
// All index lists are 0-based in each mesh's own order and sorted.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "core/Mesh.h"
#include "core/distance/MeshGraph.h"
#include "core/matching/ElementChange.h"
#include "core/matching/MeshMatching.h"

namespace mvcs::core::matching {

struct MovedVertex {
  uint32_t a, b;
  double distance;  // input units; NaN when either position is not finite
};

struct MeshDiff {
  size_t a_vertices = 0, a_faces = 0, b_vertices = 0, b_faces = 0;
  std::vector<std::pair<uint32_t, uint32_t>> vertex_matches, face_matches;  // (a, b), by a
  std::vector<uint32_t> vertices_added, vertices_deleted;                   // b, a indices
  std::vector<MovedVertex> vertices_moved;                                  // by a
  std::vector<std::pair<uint32_t, uint32_t>> vertices_attributes_changed;   // (a, b), by a
  std::vector<uint32_t> faces_added, faces_deleted;                         // b, a indices
  std::vector<std::pair<uint32_t, uint32_t>> faces_attributes_changed;      // (a, b), by a
  double max_move = 0;  // largest finite moved distance
  // Connected regions of change: deleted, added and attribute-changed faces and faces
  // with a moved or attribute-changed corner, joined through shared (or matched) vertices.
  size_t regions = 0;
  distance::EditCost cost;
  // The similarity transforms a was aligned by before matching (empty: none); moves
  // above are measured from a's aligned positions.
  Alignment alignment;

  // Nothing changed: no transform and no edit.
  bool unchanged() const { return alignment.empty() && no_edits(); }
  // No edit in the aligned frame (the transform, if any, aside).
  bool no_edits() const {
    return vertices_added.empty() && vertices_deleted.empty() && vertices_moved.empty() &&
           vertices_attributes_changed.empty() && faces_added.empty() && faces_deleted.empty() &&
           faces_attributes_changed.empty();
  }
};

struct DiffOptions {
  AttributeTolerance tolerance;    // for MeshDiff::regions only (default exact)
  bool ignore_attributes = false;  // positions and adjacency only
};

// Aligns a to b (options.align, core/matching/Alignment.h), matches the meshes in the
// aligned frame and describes the edits. Corner indices must be valid.
MeshDiff diff_meshes(const Mesh& a, const Mesh& b, const MatchOptions& options = {},
                     const DiffOptions& diff = {});

// The edits a given matching implies.
MeshDiff describe_matching(const MeshGraph& a, const MeshGraph& b, const Matching& m,
                           const DiffOptions& diff = {});

}  // namespace mvcs::core::matching
