// The one 3-vector of the cores: three doubles in the units of the mesh they come from
// (positions, offsets, normals, translations). A plain std::array, so that arrays of them
// are the flat x,y,z layout core::Mesh stores and a std::map or a k-d tree can key on them.
//
// The functions spell out each operation in a fixed order (x, then y, then z) and use no
// fused or reordered arithmetic: every core that calls them computes the same bits, which
// the matching's tie-breaking and the benchmarks' bit-for-bit comparisons rely on.
// Non-finite values propagate as IEEE arithmetic makes them; only normalized() and the
// predicates say anything about them.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>

#include "core/Mesh.h"

namespace mvcs::core::geometry {

using Vec3 = std::array<double, 3>;

inline Vec3 add(const Vec3& a, const Vec3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
inline Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3 scaled(const Vec3& a, double s) { return {a[0] * s, a[1] * s, a[2] * s}; }
inline double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }
inline double distance2(const Vec3& a, const Vec3& b) {
  const double dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return dx * dx + dy * dy + dz * dz;
}
// Euclidean distance; NaN when a coordinate is NaN.
inline double distance(const Vec3& a, const Vec3& b) { return std::sqrt(distance2(a, b)); }

// `a` over its length, or the zero vector when the length is zero or not finite (a
// degenerate face's normal): zero stands for "no direction" wherever normals are compared.
inline Vec3 normalized(const Vec3& a) {
  const double n = norm(a);
  if (!(n > 0) || !std::isfinite(n)) return {0, 0, 0};
  return {a[0] / n, a[1] / n, a[2] / n};
}

inline bool is_zero(const Vec3& a) { return a[0] == 0 && a[1] == 0 && a[2] == 0; }
inline bool is_finite(const Vec3& a) { return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]); }

// Vertex v of `m` (v < m.vertex_count()).
inline Vec3 position(const Mesh& m, uint32_t v) {
  const double* p = m.positions.data() + 3 * size_t(v);
  return {p[0], p[1], p[2]};
}

}  // namespace mvcs::core::geometry
