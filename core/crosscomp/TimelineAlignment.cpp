#include "core/crosscomp/TimelineAlignment.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/Polygon.h"

namespace mvcs::core::crosscomp {

ShapeSignature shape_signature(const Mesh& m) {
  ShapeSignature s;
  s.faces = static_cast<double>(m.face_count());
  geometry::Vec3 weighted{0, 0, 0};
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    const double a = geometry::area(m, f);
    if (!std::isfinite(a)) continue;
    const geometry::Vec3 c = geometry::centroid(m, f);
    if (!geometry::is_finite(c)) continue;
    s.area += a;
    weighted = geometry::add(weighted, geometry::scaled(c, a));
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
      s.bounds.add(geometry::position(m, m.corner_vertices[k]));
  }
  s.centroid = s.area > 0 ? geometry::scaled(weighted, 1 / s.area) : s.bounds.empty() ? weighted : s.bounds.centre();
  return s;
}

double signature_cost(const ShapeSignature& a, const ShapeSignature& b) {
  // Log ratios: doubling the faces costs the same at 10 faces as at 10,000.
  auto log_ratio = [](double x, double y) { return std::abs(std::log((x + 1) / (y + 1))); };
  double cost = log_ratio(a.faces, b.faces);
  const double scale = a.bounds.diagonal() + b.bounds.diagonal();
  if (scale > 0 && std::isfinite(scale) && !a.bounds.empty() && !b.bounds.empty()) {
    // Areas relative to the squared size, so a scaled-up copy costs its scale once.
    cost += std::abs(a.area - b.area) / (a.area + b.area + scale * scale * 1e-12) * 2;
    cost += (geometry::distance(a.bounds.lo, b.bounds.lo) + geometry::distance(a.bounds.hi, b.bounds.hi) +
             geometry::distance(a.centroid, b.centroid)) /
            scale;
  } else if (a.bounds.empty() != b.bounds.empty()) {
    cost += 3;
  }
  return cost;
}

std::vector<size_t> align_timelines(const std::vector<double>& cost, size_t n, size_t m) {
  if (n == 0 || m == 0) return {};
  std::vector<double> acc(n * m);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  auto at = [&](size_t i, size_t j) { return acc[i * m + j]; };
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < m; ++j) {
      double before = i == 0 && j == 0 ? 0 : kInf;
      if (i && j) before = std::min(before, at(i - 1, j - 1));
      if (i) before = std::min(before, at(i - 1, j));
      if (j) before = std::min(before, at(i, j - 1));
      acc[i * m + j] = before + cost[i * m + j];
    }
  // Back from the two last snapshots; a diagonal step wins ties (the shortest path).
  std::vector<size_t> partner(n, 0);
  std::vector<double> best(n, kInf);
  for (size_t i = n - 1, j = m - 1;;) {
    if (cost[i * m + j] <= best[i]) best[i] = cost[i * m + j], partner[i] = j;
    if (i == 0 && j == 0) break;
    if (i && j && at(i - 1, j - 1) <= std::min(j ? at(i, j - 1) : kInf, i ? at(i - 1, j) : kInf)) --i, --j;
    else if (j && (i == 0 || at(i, j - 1) < at(i - 1, j))) --j;
    else --i;
  }
  return partner;
}

std::vector<size_t> align_shapes(const std::vector<ShapeSignature>& a, const std::vector<ShapeSignature>& b) {
  std::vector<double> cost(a.size() * b.size());
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) cost[i * b.size() + j] = signature_cost(a[i], b[j]);
  return align_timelines(cost, a.size(), b.size());
}

}  // namespace mvcs::core::crosscomp
