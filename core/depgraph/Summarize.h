// 3DFlow's summarization (thesis ch. 3.4, as issue 6 settles it): a depgraph over the
// deltas, contracted edge by edge in order of merging cost until one node remains. The
// recorded contraction order gives every level of detail (core/depgraph/Levels.h).
//
// Graph. One node per delta. A spatial edge A->B when B deletes a face A added; a
// temporal edge between consecutive deltas. Temporal edges that duplicate a spatial
// edge and spatial edges implied by a path of spatial edges are dropped (ch. 3.4.2).
// Spatial edges order the summary (a step never precedes one it depends on); temporal
// edges only offer merges, so spatially independent work may be reordered (Fig. 3.3/3.4).
//
// Cost of merging A and B (eqs. 3.1-3.5): C = w0*St + w1*Dt + w2*Sx + w3*Dx with
//   St = (|t(A)|+|t(B)|)/avg|t|, Dt = (min|a-b| - 1)/avg|t|, avg|t| = deltas/nodes;
//   Sx = |area+(A.B) - area-(A.B)| / max(area+, area-), 0 when both are 0, where the
//        merge cancels every face one adds and the other deletes;
//   Dx = least Euclidean distance between a face A adds or deletes and one of B's, in
//        the sequence normalized so the union of its bounding boxes fits a unit cube.
//
// Contraction. The least-cost contractible edge is contracted each time: A->B is
// contractible when no other path of spatial edges leads from A to B (either way, for a
// temporal edge), so the graph stays acyclic. Costs change as nodes merge (avg|t|); an
// edge's cost is brought up to date when it reaches the top of the queue, and Dx is
// computed only then (bounds stand in before). The first delta (the initial mesh) is held
// out until two nodes remain.
//
// Pure function: no I/O, no globals. Throws std::invalid_argument for malformed deltas
// (offsets that do not match corners).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/depgraph/Delta.h"
#include "core/depgraph/FaceInstances.h"

namespace mvcs::core::depgraph {

struct SummaryOptions {
  std::array<double, 4> weights{2, 1, 4, 14};  // w0 St, w1 Dt, w2 Sx, w3 Dx (ch. 3.4.3)
  bool hold_out_initial = true;                 // ch. 3.4.3, last paragraph
};

// Node ids: 0..n-1 are the deltas; merge k creates node n+k.
struct Merge {
  uint32_t first = 0, second = 0;  // `second` comes after `first` in every level
  double cost = 0;                 // the cost when it was contracted
};

struct Summary {
  size_t deltas = 0;
  std::vector<Merge> merges;  // contraction order; size deltas-1 (or 0)
};

Summary summarize(const std::vector<Delta>& deltas, const SummaryOptions& options = {});
// The same with the faces already resolved (resolve_faces(deltas)).
Summary summarize(const std::vector<Delta>& deltas, const FaceInstances& faces, const SummaryOptions& options = {});

}  // namespace mvcs::core::depgraph
