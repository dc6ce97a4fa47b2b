// Isomap (Tenenbaum et al. 2000) of snapshots from their pairwise distances: CrossComp's
// edit-distance coordinates (thesis ch. 5.6, Fig. 5.6).
//
// The neighbourhood graph joins each snapshot to its k nearest snapshots and, so that
// the graph joins every workflow, to its nearest snapshot of every other workflow (the
// thesis's forced neighbours); edges are undirected and weighted by the distance.
// Geodesic distances are shortest paths in that graph (Dijkstra from every node); pairs
// the graph does not join get the largest geodesic found. Classical MDS of the geodesics
// (Eigen's SelfAdjointEigenSolver on the double-centred squared distances) gives the
// coordinates, the largest eigenvalues' axes first; an axis with a non-positive
// eigenvalue is 0.
//
// Pure; deterministic whatever `threads`. Units are the distances'.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace mvcs::core::crosscomp {

struct IsomapOptions {
  size_t k = 10;         // nearest neighbours (thesis: 10)
  unsigned threads = 2;  // for the shortest paths
};

// `distance`: n x n, row-major, symmetric; `group[i]`: the workflow of row i. Returns a
// point in 3D per row.
std::vector<std::array<double, 3>> isomap(const std::vector<double>& distance, const std::vector<size_t>& group,
                                          const IsomapOptions& options = {});

}  // namespace mvcs::core::crosscomp
