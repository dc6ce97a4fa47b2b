#include "core/distance/TriangleDistance.h"

#include <algorithm>
#include <cmath>

namespace mvcs::core::distance {

namespace {

using geometry::cross;
using geometry::dot;
using geometry::sub;
inline double dist2(const Vec3& a, const Vec3& b) { return geometry::distance2(a, b); }
// a + t d
inline Vec3 lerp(const Vec3& a, const Vec3& d, double t) { return {a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]}; }

// Closest points of segments p1q1 and p2q2 (Ericson, Real-Time Collision Detection 5.1.9).
double segment_distance2(const Vec3& p1, const Vec3& q1, const Vec3& p2, const Vec3& q2) {
  Vec3 d1 = sub(q1, p1), d2 = sub(q2, p2), r = sub(p1, p2);
  double a = dot(d1, d1), e = dot(d2, d2), f = dot(d2, r);
  const double eps = 1e-30;
  double s, t;
  if (a <= eps && e <= eps) return dot(r, r);
  if (a <= eps) {
    s = 0;
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    double c = dot(d1, r);
    if (e <= eps) {
      t = 0;
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      double b = dot(d1, d2), denom = a * e - b * b;
      s = denom > eps ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return dist2(lerp(p1, d1, s), lerp(p2, d2, t));
}

// Whether segment pq crosses triangle t (non-degenerate t only; degenerate cases are
// covered by the edge distances).
bool segment_crosses(const Vec3& p, const Vec3& q, const Triangle& t) {
  Vec3 e1 = sub(t[1], t[0]), e2 = sub(t[2], t[0]);
  Vec3 n = cross(e1, e2);
  double nn = dot(n, n);
  if (nn <= 1e-300) return false;
  double dp = dot(n, sub(p, t[0])), dq = dot(n, sub(q, t[0]));
  if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0)) return false;
  if (dp == dq) return false;  // parallel to the plane: edge distances decide
  double s = dp / (dp - dq);
  Vec3 x = lerp(p, sub(q, p), s);
  // Inside test by barycentric signs.
  Vec3 c0 = cross(sub(t[1], t[0]), sub(x, t[0]));
  Vec3 c1 = cross(sub(t[2], t[1]), sub(x, t[1]));
  Vec3 c2 = cross(sub(t[0], t[2]), sub(x, t[2]));
  return dot(c0, n) >= 0 && dot(c1, n) >= 0 && dot(c2, n) >= 0;
}

}  // namespace

double point_triangle_distance2(const Vec3& p, const Triangle& t) {
  // Ericson 5.1.5, closest point on triangle.
  const Vec3 &a = t[0], &b = t[1], &c = t[2];
  Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  double d1 = dot(ab, ap), d2 = dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return dist2(p, a);
  Vec3 bp = sub(p, b);
  double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist2(p, b);
  double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) {
    double den = d1 - d3;
    return dist2(p, den != 0 ? lerp(a, ab, d1 / den) : a);
  }
  Vec3 cp = sub(p, c);
  double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist2(p, c);
  double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) {
    double den = d2 - d6;
    return dist2(p, den != 0 ? lerp(a, ac, d2 / den) : a);
  }
  double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) {
    double den = (d4 - d3) + (d5 - d6);
    return dist2(p, den != 0 ? lerp(b, sub(c, b), (d4 - d3) / den) : b);
  }
  double sum = va + vb + vc;
  if (!(std::abs(sum) > 1e-300)) {
    // Degenerate triangle: nearest of its edges.
    return std::min({segment_distance2(p, p, a, b), segment_distance2(p, p, b, c), segment_distance2(p, p, c, a)});
  }
  double v = vb / sum, w = vc / sum;
  Vec3 x = {a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w, a[2] + ab[2] * v + ac[2] * w};
  return dist2(p, x);
}

double polygon_point_distance(std::span<const Vec3> c, const Vec3& p) {
  double best = INFINITY;
  geometry::for_each_fan_triangle(uint32_t(c.size()), [&](uint32_t i, uint32_t j, uint32_t k) {
    best = std::min(best, point_triangle_distance2(p, {c[i], c[j], c[k]}));
  });
  return std::sqrt(best);
}

double triangles_distance(std::span<const Triangle> a, std::span<const Triangle> b) {
  double best = INFINITY;
  for (const Triangle& s : a)
    for (const Triangle& t : b) best = std::min(best, triangle_distance(s, t));
  return best;
}

double triangle_distance(const Triangle& a, const Triangle& b) {
  // Only triangles whose boxes overlap can cross.
  bool overlap = true;
  for (int k = 0; k < 3 && overlap; ++k) {
    double alo = std::min({a[0][k], a[1][k], a[2][k]}), ahi = std::max({a[0][k], a[1][k], a[2][k]});
    double blo = std::min({b[0][k], b[1][k], b[2][k]}), bhi = std::max({b[0][k], b[1][k], b[2][k]});
    overlap = alo <= bhi && blo <= ahi;
  }
  for (int i = 0; i < 3 && overlap; ++i) {
    if (segment_crosses(a[i], a[(i + 1) % 3], b)) return 0;
    if (segment_crosses(b[i], b[(i + 1) % 3], a)) return 0;
  }
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    best = std::min(best, point_triangle_distance2(a[i], b));
    best = std::min(best, point_triangle_distance2(b[i], a));
    for (int j = 0; j < 3; ++j)
      best = std::min(best, segment_distance2(a[i], a[(i + 1) % 3], b[j], b[(j + 1) % 3]));
  }
  return std::sqrt(best);
}

}  // namespace mvcs::core::distance
