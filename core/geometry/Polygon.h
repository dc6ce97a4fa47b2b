// Polygons as the cores see them: a face's corners in order, of any count, planar or not.
//
// Each function takes the corners either as a face of a core::Mesh (by index) or as a
// span of points (the corner lists of core/depgraph's deltas); both give the same bits
// for the same corners. Non-finite corners propagate into the results (callers that draw
// or index skip such faces first).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "core/Mesh.h"
#include "core/geometry/Vec3.h"

namespace mvcs::core::geometry {

using Triangle = std::array<Vec3, 3>;

// Fan triangulation from the first corner: calls f(0, k, k + 1) for k = 1 .. n-2 (corner
// indices within the polygon). A polygon of one or two corners, a point or a segment,
// gives the one degenerate triangle f(0, n-1, n-1), so that distances still see it; none
// for zero corners.
template <class F>
void for_each_fan_triangle(uint32_t n, F&& f) {
  if (n == 0) return;
  if (n < 3) {
    f(0u, n - 1, n - 1);
    return;
  }
  for (uint32_t k = 1; k + 1 < n; ++k) f(0u, k, k + 1);
}

// Newell's normal: well defined for non-planar and concave polygons; its length is twice
// the area of a planar polygon; zero for fewer than three distinct corners.
template <class At>
Vec3 newell_normal(uint32_t n, const At& at) {
  Vec3 normal{0, 0, 0};
  for (uint32_t k = 0; k < n; ++k) {
    const Vec3 p = at(k), q = at(k + 1 == n ? 0 : k + 1);
    normal[0] += (p[1] - q[1]) * (p[2] + q[2]);
    normal[1] += (p[2] - q[2]) * (p[0] + q[0]);
    normal[2] += (p[0] - q[0]) * (p[1] + q[1]);
  }
  return normal;
}

// Mean of the corners (their sum over their count); zero for no corners.
template <class At>
Vec3 centroid(uint32_t n, const At& at) {
  Vec3 c{0, 0, 0};
  for (uint32_t k = 0; k < n; ++k) {
    const Vec3 p = at(k);
    for (int i = 0; i < 3; ++i) c[i] += p[i];
  }
  if (n)
    for (int i = 0; i < 3; ++i) c[i] /= double(n);
  return c;
}

// Sum of the fan triangles' areas (units squared); 0 below three corners.
template <class At>
double area(uint32_t n, const At& at) {
  if (n < 3) return 0;
  double sum = 0;
  const Vec3 p0 = at(0);
  for_each_fan_triangle(n, [&](uint32_t, uint32_t j, uint32_t k) {
    sum += 0.5 * norm(cross(sub(at(j), p0), sub(at(k), p0)));
  });
  return sum;
}

// The same for a face of a mesh (f < m.face_count()) ...
inline auto corner_positions(const Mesh& m, uint32_t f) {
  const uint32_t* c = m.corner_vertices.data() + m.face_offsets[f];
  return [&m, c](uint32_t k) { return position(m, c[k]); };
}
inline Vec3 newell_normal(const Mesh& m, uint32_t f) { return newell_normal(m.face_size(f), corner_positions(m, f)); }
inline Vec3 centroid(const Mesh& m, uint32_t f) { return centroid(m.face_size(f), corner_positions(m, f)); }
inline double area(const Mesh& m, uint32_t f) { return area(m.face_size(f), corner_positions(m, f)); }

// ... and for corners given as points.
inline auto corner_positions(std::span<const Vec3> corners) {
  return [corners](uint32_t k) -> const Vec3& { return corners[k]; };
}
inline Vec3 newell_normal(std::span<const Vec3> c) { return newell_normal(uint32_t(c.size()), corner_positions(c)); }
inline Vec3 centroid(std::span<const Vec3> c) { return centroid(uint32_t(c.size()), corner_positions(c)); }
inline double area(std::span<const Vec3> c) { return area(uint32_t(c.size()), corner_positions(c)); }

}  // namespace mvcs::core::geometry
