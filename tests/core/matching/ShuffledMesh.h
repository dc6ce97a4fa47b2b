// Test fixtures for the matching core: a mesh with its elements shuffled as
// edit_pair.py shuffles them, and a mesh's positions and faces alone.
#pragma once

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <vector>

#include "core/Mesh.h"

namespace mvcs::test {

using core::Mesh;

// A copy of `m` with vertices and faces permuted and each face's corners rotated, as
// edit_pair.py's shuffle does. perm_v[new] = old, perm_f[new] = old.
struct Shuffled {
  Mesh mesh;
  std::vector<uint32_t> vertex_origin, face_origin;
};

inline Shuffled shuffle(const Mesh& m, uint32_t seed) {
  std::mt19937 rng(seed);
  Shuffled s;
  s.vertex_origin.resize(m.vertex_count());
  std::iota(s.vertex_origin.begin(), s.vertex_origin.end(), 0u);
  std::shuffle(s.vertex_origin.begin(), s.vertex_origin.end(), rng);
  std::vector<uint32_t> where(m.vertex_count());
  for (uint32_t i = 0; i < where.size(); ++i) where[s.vertex_origin[i]] = i;
  s.face_origin.resize(m.face_count());
  std::iota(s.face_origin.begin(), s.face_origin.end(), 0u);
  std::shuffle(s.face_origin.begin(), s.face_origin.end(), rng);
  s.mesh.positions.resize(m.positions.size());
  for (uint32_t i = 0; i < where.size(); ++i)
    for (int k = 0; k < 3; ++k) s.mesh.positions[3 * i + k] = m.positions[3 * s.vertex_origin[i] + k];
  for (uint32_t f : s.face_origin) {
    uint32_t n = m.face_size(f), r = n ? rng() % n : 0;
    for (uint32_t k = 0; k < n; ++k) s.mesh.corner_vertices.push_back(where[m.corner_vertices[m.face_offsets[f] + (k + r) % n]]);
    s.mesh.face_offsets.push_back(static_cast<uint32_t>(s.mesh.corner_vertices.size()));
  }
  return s;
}

// Positions and faces only (attributes are compared separately).
inline Mesh bare(const Mesh& m) {
  Mesh out;
  out.positions = m.positions;
  out.face_offsets = m.face_offsets;
  out.corner_vertices = m.corner_vertices;
  return out;
}

}  // namespace mvcs::test
