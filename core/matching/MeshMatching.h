// MeshGit's mesh matching (thesis ch. 4.4-4.5): which vertices and faces of mesh `a`
// correspond to which of mesh `b`, found by approximately minimizing the mesh edit
// distance with the iterative greedy algorithm.
//
// The pipeline, all deterministic:
//  1. Fast path (the thesis's initialization, made exact). Faces whose corner
//     positions are bit-identical (as a cycle, whatever the rotation) are matched in
//     linear time, and their corners with them; where several faces or vertices share
//     positions (seams, coincident vertices, duplicate faces) the already matched
//     adjacency decides. Remaining vertices with a unique bit-identical position are
//     matched too. A small edit of a huge mesh costs O(n) here plus work proportional
//     to the edit below.
//  1b. Topology seeds. Faces whose corners' connectivity colours (ColourRefinement.h)
//     are each unique in both meshes and name a face of b, corners in cyclic order, are
//     matched whatever their geometry: a part that bent, was posed or sculpted away from
//     every bit-identical position still has anchors. (A turned, scaled or mirrored part
//     is aligned before matching instead: Alignment.h, run by diff_meshes and the merge.)
//  2. Greedy step. Faces that moved rigidly (every corner by the same translation) are
//     seeded first, the translation most faces share first. Candidate face pairs then
//     come from the adjacency of matched elements (faces around a matched vertex,
//     which include those across a matched edge) and, when that is exhausted, from the
//     `knn` nearest unmatched faces. The cheapest change of the edit distance is
//     applied first, and a pair held by more kept adjacencies always goes before one
//     held by fewer, so where connectivity is unchanged adjacency carries the match
//     however far the geometry moved. A face pair is only accepted with its corners
//     matched in cyclic order, so every matched face keeps its orientation and adjacency.
//  3. Backtracking. Matched regions (faces joined by adjacencies preserved on both
//     sides) smaller than `backtrack_ratio` of their connected component are unmatched,
//     unless they hold fast-path matches, rigid-move seeds or topology seeds. Steps 2-3 run
//     `iterations` times, halving the ratio and scaling the geometric weight by
//     `geometric_decay` each time.
//  4. Leftover vertices (all of whose faces changed) pair with their cheapest nearby
//     unmatched vertex.
//
// Where this departs from the thesis, measured on edit_pair.py cases: the thesis
// initializes by nearest neighbours within 0.1 (unit-edge units); doing that before the
// greedy step lowered beast sculpt vertex accuracy from 1.0 to 0.9965 (on meshes of
// uneven density 0.1 average edges spans several local edges), so the initialization is
// the bit-identical fast path. Rigid-move seeds and the turn limits are additions.
//
// Units: both meshes are scaled by one factor so that the average edge over both has
// unit length (Matching::scale); options' distances are in those units.
#pragma once

#include <cstdint>
#include <vector>

#include "core/Mesh.h"
#include "core/matching/Alignment.h"
#include "core/distance/EditDistance.h"
#include "core/distance/MeshGraph.h"

namespace mvcs::core::matching {

using distance::build_mesh_graph;
using distance::build_mesh_graphs;
using distance::kUnmatched;
using distance::MeshGraph;
using geometry::Vec3;

struct MatchOptions {
  int iterations = 4;             // greedy + backtracking rounds
  double backtrack_ratio = 0.08;  // of the component's face count; halved per round
  double geometric_weight = 1.0;  // multiplies the geometric cost
  double geometric_decay = 0.75;  // per round
  int knn = 10;                   // nearest unmatched faces considered as seeds
  // A seed, having no adjacency to vouch for it, must face within 60 degrees of its
  // partner (1 - n.n' at most this): an extrusion's side wall is not the face it rose from.
  double max_seed_normal_term = 0.5;
  // A face grown from its neighbours with two or more new corners may not turn by more
  // than this (1 - n.n') beyond the turn of those neighbours: a sculpt turns neighbouring
  // faces together, while a side wall stands at right angles to the face it would replace.
  double max_turn = 0.5;
  // Faces whose corners all moved by one translation (an extruded cap, a moved part)
  // are seeded first, the most shared translation first; "one translation" allows this much
  // corner deviation, relative to the face's mean edge.
  double translation_tolerance = 1e-6;
  // Topology seeds: faces whose corners' connectivity colours (ColourRefinement.h, this
  // many rings) are unique in both meshes and name a face of b are matched before the
  // greedy step, however far they moved.
  bool topology_seeds = true;
  int colour_rounds = 4;
  // CrossComp's changes for matching different artists' final meshes (thesis ch. 5.5,
  // footnote 1): normal terms as 1 - |n.n'|, so a flipped face still matches, and one more
  // greedy pass after the rounds without the turn limits (max_turn, max_seed_normal_term),
  // so that twisted faces and faces whose adjacency did not carry them match too.
  bool absolute_normals = false;
  bool final_free_pass = false;
  unsigned threads = 2;           // for graph builds and seed costs; results do not depend on it
  // The frame search that diff_meshes and the merge run before matching (Alignment.h);
  // match_graphs itself matches in the frames it is given.
  AlignOptions align;
};

// The correspondence found (vertex_a_to_b ... face_b_to_a, distance::Correspondence) and
// how it was found.
struct Matching : distance::Correspondence {
  // Fast-path matches (bit-identical positions), rigid-move seeds and topology seeds; the
  // rest came from the greedy step's growth and geometric seeds.
  std::vector<uint8_t> face_exact_a;
  double scale = 1;  // distances in the cost are input distance * scale (distance::unit_edge_scale)
  distance::EditCost cost;  // distance::edit_cost with the thesis's weights
};

// A hash per face of its corners' position bits as a cycle (whatever corner it starts
// at): the fast path's identity. Equal faces hash equal; different faces collide with a
// chance of about 2^-64 per pair.
std::vector<uint64_t> face_position_hashes(const MeshGraph& g);

// Matches two meshes. Corner indices must be valid (core::mesh_problem() is empty).
Matching match_meshes(const Mesh& a, const Mesh& b, const MatchOptions& options = {});
Matching match_graphs(const MeshGraph& a, const MeshGraph& b, const MatchOptions& options = {});

}  // namespace mvcs::core::matching
