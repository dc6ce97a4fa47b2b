// The snapshot edit distance of CrossComp (thesis ch. 5.5, footnote 2) for every pair of
// many snapshots, fast: the face terms of the mesh edit distance (EditDistance.h) under
// the correspondence that equal face labels give, divided by the two snapshots' face
// count.
//
// A workflow's consecutive snapshots differ in a few faces, so a row of the matrix is
// computed along each workflow incrementally: one snapshot pair in full, then per step
// only the terms of the faces whose label, position, normal, valence or neighbours
// changed (and of the adjacent pairs they are in). The terms are summed in fixed point
// (kTermUnit), so an incremental sum is exactly the full sum of the same state: the
// matrix does not depend on the order of work or on `threads`, and is exactly symmetric.
// It equals edit_cost(a, b, by-label correspondence, {faces_only, scale = options.scale})
// / (faces of a + faces of b) up to the rounding of each term to 2^-36.
//
// One scale for all pairs (SnapshotDistanceOptions::scale; MeshGit's edit distance scales
// each pair to its own unit edge): a row's entries are then in one unit and comparable.
//
// Pure functions; graphs and labels are not owned and must outlive the call.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "core/distance/EditDistance.h"
#include "core/distance/MeshGraph.h"

namespace mvcs::core::distance {

// A snapshot's graph and a label per face: labels < the label count, no label twice in
// one snapshot.
struct LabelledGraph {
  const MeshGraph* graph = nullptr;
  const std::vector<uint32_t>* labels = nullptr;
};

struct SnapshotDistanceOptions {
  // The term weights and |n.n'| (EditDistanceOptions::absolute_normals); face terms only.
  EditDistanceOptions terms;
  // Distances are multiplied by this before position_term (1 / the average edge length
  // of all the snapshots, in the caller's hands).
  double scale = 1;
  unsigned threads = 2;
};

// Terms are rounded to multiples of 1/kTermUnit.
inline constexpr double kTermUnit = 68719476736.0;  // 2^36

// The n x n matrix (row-major; n = all snapshots, the sequences concatenated) of snapshot
// distances: 0 on the diagonal and for pairs with no faces, symmetric, >= 0. Each
// sequence is a workflow's snapshots in time order (any order is correct; time order is
// fast). std::invalid_argument for a label >= label_count or a label twice in a snapshot.
// `rows_done` (optional) hears how many rows are done, from the calling thread only.
std::vector<double> snapshot_distances(const std::vector<std::vector<LabelledGraph>>& sequences, uint32_t label_count,
                                       const SnapshotDistanceOptions& options,
                                       const std::function<void(size_t)>& rows_done = {});

}  // namespace mvcs::core::distance
