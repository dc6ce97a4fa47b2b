// Colour refinement (one-dimensional Weisfeiler-Leman) of a mesh's vertex graph: a
// 64-bit colour per vertex that depends only on the connectivity around it, so that a
// vertex keeps its colour however far the geometry moved (a turn, a unit change, a pose,
// a sculpt) and two vertices with different colours cannot correspond while their
// `rounds`-ring neighbourhoods are unchanged.
//
// Round 0 colours a vertex by its number of neighbours and the sizes of its faces; each
// round then mixes in the multiset of the neighbours' colours. Colours of two meshes are
// comparable (one hash function, no per-mesh state). Vertices of a symmetric mesh's
// mirror images share colours; so do those of a regular grid's interior.
//
// Pure and deterministic; runs on `threads` threads for large graphs, same result.
#pragma once

#include <cstdint>
#include <vector>

#include "core/distance/MeshGraph.h"

namespace mvcs::core::matching {

std::vector<uint64_t> refine_colours(const distance::MeshGraph& g, int rounds, unsigned threads = 1);

}  // namespace mvcs::core::matching
