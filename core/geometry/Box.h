// The one axis-aligned box of the cores: bounds of points in their own units.
//
// A default box is empty (lo = +inf, hi = -inf). add() skips NaN coordinates (a NaN never
// compares below lo or above hi), so a box bounds the comparable coordinates of what was
// added; infinite coordinates widen it to infinity.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/geometry/Vec3.h"

namespace mvcs::core::geometry {

struct Box {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};

  void add(const Vec3& p) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  }
  void add(const Box& b) {
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], b.lo[k]), hi[k] = std::max(hi[k], b.hi[k]);
  }
  bool empty() const { return lo[0] > hi[0]; }
  // hi - lo; zero when empty.
  Vec3 extent() const { return empty() ? Vec3{0, 0, 0} : sub(hi, lo); }
  double diagonal() const { return norm(extent()); }
  Vec3 centre() const { return {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2}; }
};

// Squared least distance between the boxes' points (0 when they overlap); the boxes must
// not be empty.
inline double distance2(const Box& a, const Box& b) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double d = std::max({0.0, a.lo[k] - b.hi[k], b.lo[k] - a.hi[k]});
    s += d * d;
  }
  return s;
}
inline double distance2(const Box& a, const Vec3& p) { return distance2(a, Box{p, p}); }

// Least distance between the boxes' points; infinite when either is empty.
inline double distance(const Box& a, const Box& b) {
  if (a.empty() || b.empty()) return Box::kInf;
  return std::sqrt(distance2(a, b));
}

}  // namespace mvcs::core::geometry
