// Predicted positions (docs/format.md, "Predicted positions"): the vertex positions of a
// block that holds a whole mesh (a first version's delta) coded as what a parallelogram
// rule, applied to the vertices before each one, fails to predict, in the exact decimal
// domain of the file: every coordinate is an integer times one power of ten, so
// prediction and residual are integer arithmetic and the values come back bit for bit.
//
// Dense meshes list vertices near their neighbours, so most vertices have a face whose
// other corners came earlier; the prediction then misses by the surface's curvature,
// not by the distance between neighbours. On the 496k-face ogre the positions take
// 0.81 MB at zstd -19 against 1.17 MB in the delta coding (bench/bench_chain.cpp).
//
// Contract
// - encode_predicted_positions() returns the bytes when the positions can be coded so
//   (decimal positions, all finite and none −0.0, one power of ten for all with every
//   integer below 10^17, every corner index below the vertex count) and the integer
//   domain is estimated to pay against the decimal coding; nullopt otherwise. Each axis
//   is predicted from the faces or from the vertex before, whichever an entropy estimate
//   finds smaller.
// - decode_predicted_positions() reads them into `m.positions`, which holds
//   3 × vertex_count() values already, from `m`'s faces (already read); malformed bytes
//   or corner indices out of range raise CorruptObject through `r`.
// - Pure functions; thread-safe.
#pragma once

#include <optional>
#include <string>

#include "core/Mesh.h"
#include "objects/ByteReader.h"

namespace mvcs::objects {

std::optional<std::string> encode_predicted_positions(const core::Mesh& m);
void decode_predicted_positions(ByteReader& r, core::Mesh& m);

}  // namespace mvcs::objects
