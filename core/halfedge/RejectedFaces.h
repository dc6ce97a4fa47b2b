// The faces that halfedge-based tools will reject or split: a derived view of a mesh
// through OpenMesh, never stored.
//
// mvcs keeps faces as committed (core/Mesh.h); most mesh libraries and DCC tools keep
// a halfedge structure instead, which cannot hold some of them, and drop such a face or
// split its vertices apart when they read the file. halfedge_rejected_faces() builds an
// OpenMesh PolyMesh from `mesh`, adding the faces in file order with add_face, and
// returns every face add_face refused, with why:
//
//   too_few_corners       fewer than three corners (not offered to add_face)
//   repeated_vertex       a corner repeats `vertex` (not offered to add_face)
//   inconsistent_winding  a neighbour already has this directed edge: the two faces
//                         are wound against each other (`edge` as this face has it,
//                         `neighbour` the earlier face)
//   nonmanifold_edge      both sides of the edge already have a face (a third face on
//                         it; `neighbour` the earlier face with this direction)
//   bowtie_vertex         `vertex` would join two fans of faces at one vertex that a
//                         halfedge can link in no order (a fan already closed around
//                         it, or separate fans with no gap between them left)
//
// Which face of an offending pair is reported follows file order (the later one).
// Polylines are not faces and are ignored. Positions play no part.
//
// Errors: std::bad_alloc only. OpenMesh reports refusals on its own error stream
// (omerr); it is switched off, since the library does not print. Not thread-safe
// against other code using OpenMesh's streams at the same time.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/Mesh.h"

namespace mvcs::core::halfedge {

enum class Rejection { too_few_corners, repeated_vertex, inconsistent_winding, nonmanifold_edge, bowtie_vertex };

// "too_few_corners", ... as listed above (the names docs/json.md uses).
const char* rejection_name(Rejection r);

struct RejectedFace {
  uint32_t face = 0;
  Rejection reason = Rejection::too_few_corners;
  uint32_t vertex = 0;                 // bowtie_vertex: where the fans meet; repeated_vertex
  std::array<uint32_t, 2> edge{0, 0};  // inconsistent_winding, nonmanifold_edge: from, to
  std::optional<uint32_t> neighbour;   // inconsistent_winding, nonmanifold_edge
  bool operator==(const RejectedFace&) const = default;
};

// In face order.
std::vector<RejectedFace> halfedge_rejected_faces(const Mesh& mesh);

}  // namespace mvcs::core::halfedge
