// Small helpers over core::Mesh for the merge tests: vertex positions and face centroids.
#pragma once

#include <array>
#include <cstdint>

#include "core/Mesh.h"

namespace mvcs::core::merge::test_mesh {

using P = std::array<double, 3>;

inline P pos(const Mesh& m, uint32_t v) { return {m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]}; }

inline P centroid(const Mesh& m, uint32_t f) {
  P c{0, 0, 0};
  for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
    for (int i = 0; i < 3; ++i) c[i] += m.positions[3 * m.corner_vertices[k] + i];
  for (double& x : c) x /= m.face_size(f);
  return c;
}

}  // namespace mvcs::core::merge::test_mesh
