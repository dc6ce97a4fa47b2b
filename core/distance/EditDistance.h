// The mesh edit distance of MeshGit (thesis ch. 4.4, eqs. 4.1-4.3) between two meshes'
// graphs (core/distance/MeshGraph.h) under a correspondence of their elements:
//
//   C(O) = C_u(O) + C_g(O) + C_a(O)
//   C_u = number of unmatched vertices and faces on both sides                 (eq. 4.1)
//   C_g = sum over matched pairs e -> e' of d/(d+1) + (1 - n.n')               (eq. 4.2)
//   C_a = sum over adjacent pairs (e1, e2) of each side of 1/(v(e1)+v(e2)) when
//         their partners are not adjacent (or not both matched), else
//         w/(v(e1)+v(e2)) with w = |d - d'| / (d + d')                          (eq. 4.3)
//
// d is the Euclidean distance in unit-edge units: both meshes scaled by one factor so
// that the average edge over both has length 1 (unit_edge_scale). v(e) is the valence of
// node e in its graph. Adjacencies are face-face (shared edge), face-vertex (corner) and
// vertex-vertex (edge). Positions: vertices' own, faces' centroids; normals: faces'
// unit Newell normals, vertices' the normalized mean of their faces'; a zero normal (a
// degenerate face) matches only another zero normal.
//
// The terms are inline: the matcher evaluates them in its inner loop for the change of
// the distance that one more matched face pair makes (core/matching/MeshMatching.cpp).
//
// Snapshot edit distance (thesis ch. 5.5, CrossComp; `mvcs compare`, issue 16). Two
// snapshots of different workflows are compared by a distance of the same form over
// faces only (ch. 5.5 footnote 2), with the correspondence given (face labels carried
// along each workflow and across the workflows' final states, core/crosscomp) instead
// of searched, and with normals compared regardless of orientation (|n.n'|, footnote 1):
// edit_cost with EditDistanceOptions::faces_only and ::absolute_normals.
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/distance/MeshGraph.h"
#include "core/geometry/Vec3.h"

namespace mvcs::core::distance {

using geometry::Vec3;

inline constexpr int32_t kUnmatched = -1;

// A partial one-to-one correspondence between the vertices and faces of meshes a and b
// (the thesis's O): partner index or kUnmatched, both directions consistent.
struct Correspondence {
  std::vector<int32_t> vertex_a_to_b, vertex_b_to_a;
  std::vector<int32_t> face_a_to_b, face_b_to_a;
};

// The thesis's weights of the three terms (all 1; the matcher scales its geometric
// term per round on its own, core/matching/MeshMatching.h).
struct EditDistanceOptions {
  double unmatched_weight = 1;
  double geometric_weight = 1;
  double adjacency_weight = 1;
  // Only the face terms (CrossComp's snapshot edit distance): unmatched faces, matched
  // face pairs, face-face adjacencies; the vertex maps are then not read (may be empty).
  bool faces_only = false;
  // The normal term as 1 - |n.n'|: a flipped face costs nothing for its orientation.
  bool absolute_normals = false;
  // Distances are multiplied by this before position_term; 0: by unit_edge_scale(a, b),
  // MeshGit's unit edge of the pair (CrossComp uses one scale for all its pairs).
  double scale = 0;
  // Threads for the two sides' adjacency terms (1: the caller's thread only, for callers
  // that run many small costs in parallel themselves).
  unsigned threads = 2;
};

// The terms of C(O), unweighted, and their weighted sum.
struct EditCost {
  double unmatched = 0;
  double geometric = 0;
  double adjacency = 0;
  double total = 0;
};

// Cost of one unmatched element (eq. 4.1): C_u counts them.
inline constexpr double kUnmatchedCost = 1;

// Position term of eq. 4.2 for a distance d in unit-edge units: d/(d+1), bounded, so
// distant elements can still match at a price. A non-finite distance saturates at 1.
inline double position_term(double d) { return std::isfinite(d) ? d / (d + 1) : 1.0; }

// Orientation term of eq. 4.2 for unit normals (or zero for "none"): 1 - n.m, or
// 1 - |n.m| when `absolute`; two zero normals cost 0, one zero normal costs 1, equal
// normals exactly 0 (so identical meshes are at distance 0, not at round-off).
inline double normal_term(const Vec3& n, const Vec3& m, bool absolute = false) {
  bool zn = geometry::is_zero(n), zm = geometry::is_zero(m);
  if (zn && zm) return 0;
  if (zn || zm) return 1;
  if (n == m) return 0;
  double d = geometry::dot(n, m);
  return 1 - (absolute ? std::abs(d) : d);
}

// w of eq. 4.3 for an adjacent pair d apart on one side and e apart on the other: the
// relative change of their distance; 0 when both are 0 or the sum is not finite.
inline double adjacency_weight(double d, double e) {
  return (d + e > 0 && std::isfinite(d + e)) ? std::abs(d - e) / (d + e) : 0;
}

// The factor that makes the average edge over both meshes 1 (1 when there are no
// edges of finite, positive mean length).
double unit_edge_scale(const MeshGraph& a, const MeshGraph& b);

// C(O) for the correspondence `c` between the graphs (its arrays sized to them; with
// faces_only, only the face arrays). Computes the two sides' adjacency terms on two
// threads when options.threads >= 2.
EditCost edit_cost(const MeshGraph& a, const MeshGraph& b, const Correspondence& c,
                   const EditDistanceOptions& options = {});

}  // namespace mvcs::core::distance
