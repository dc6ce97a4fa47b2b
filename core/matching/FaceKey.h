// Internal to core/matching (the matcher's fast path and rigid-move seeds): a face as a
// hashed cycle of per-corner bit triples, the same whatever corner the cycle starts at.
// Not an API: the names live in mvcs::core::matching::detail.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "core/matching/MeshMatching.h"

namespace mvcs::core::matching::detail {

// Bits of a vertex position: the fast path's identity, so -0.0 and 0.0 differ and NaNs
// with equal payloads are equal, exactly as the stored mesh keeps them.
struct PositionBits {
  uint64_t x, y, z;
  auto operator<=>(const PositionBits&) const = default;
};
inline PositionBits position_bits(const MeshGraph& g, uint32_t v) {
  const double* p = g.mesh->positions.data() + 3 * v;
  return {std::bit_cast<uint64_t>(p[0]), std::bit_cast<uint64_t>(p[1]), std::bit_cast<uint64_t>(p[2])};
}

inline uint64_t mix(uint64_t h, uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h *= 0xff51afd7ed558ccdULL;
  return h ^ (h >> 33);
}

// A face as a cycle of per-corner triples (positions, or offsets from the centroid): the
// rotation whose sequence is lexicographically smallest, and a hash of that sequence.
struct FaceKey {
  uint64_t hash;
  uint32_t face;
  uint32_t start;
};

template <class CornerBits>
FaceKey cyclic_key(size_t n, uint32_t face, const CornerBits& bits) {
  uint32_t start = 0;
  auto less_from = [&](size_t s, size_t t) {
    for (size_t k = 0; k < n; ++k) {
      auto ps = bits((s + k) % n), pt = bits((t + k) % n);
      if (ps != pt) return ps < pt;
    }
    return false;
  };
  for (size_t s = 1; s < n; ++s)
    if (less_from(s, start)) start = static_cast<uint32_t>(s);
  uint64_t h = mix(0x243f6a8885a308d3ULL, n);
  for (size_t k = 0; k < n; ++k) {
    auto p = bits((start + k) % n);
    h = mix(mix(mix(h, p.x), p.y), p.z);
  }
  return {h, face, start};
}

inline FaceKey face_key(const MeshGraph& g, uint32_t f) {
  auto c = g.corners(f);
  return cyclic_key(c.size(), f, [&](size_t k) { return position_bits(g, c[k]); });
}

// The face's shape up to translation: corner offsets from the centroid, rounded to
// `quantum`. Rigidly translated copies share it (but for rounding at a cell border).
inline FaceKey shape_key(const MeshGraph& g, uint32_t f, double quantum) {
  auto c = g.corners(f);
  const Vec3& o = g.face_centroids[f];
  auto cell = [&](double x) { return std::bit_cast<uint64_t>(static_cast<int64_t>(std::llround(x / quantum))); };
  return cyclic_key(c.size(), f, [&](size_t k) {
    Vec3 p = g.position(c[k]);
    return PositionBits{cell(p[0] - o[0]), cell(p[1] - o[1]), cell(p[2] - o[2])};
  });
}

}  // namespace mvcs::core::matching::detail
