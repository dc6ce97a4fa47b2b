// The exact Euclidean distance between two triangles in 3D (degenerate triangles, points
// and segments included): zero when they touch or cross, else the least of the
// corner-to-triangle and edge-to-edge distances.
#pragma once

#include <array>

namespace mvcs::core::depgraph {

using Point = std::array<double, 3>;
using Triangle = std::array<Point, 3>;

double triangle_distance(const Triangle& a, const Triangle& b);

// Squared distance from p to triangle t.
double point_triangle_distance2(const Point& p, const Triangle& t);

}  // namespace mvcs::core::depgraph
