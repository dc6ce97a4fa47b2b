// The exact Euclidean distance between two triangles in 3D (degenerate triangles, points
// and segments included): zero when they touch or cross, else the least of the
// corner-to-triangle and edge-to-edge distances.
#pragma once

#include <cstddef>
#include <span>

#include "core/geometry/Polygon.h"

namespace mvcs::core::depgraph {

using Point = geometry::Vec3;
using geometry::Triangle;

double triangle_distance(const Triangle& a, const Triangle& b);

// Squared distance from p to triangle t.
double point_triangle_distance2(const Point& p, const Triangle& t);

// Distance from p to the face with these corners (its fan triangles; a point or a segment
// for one or two corners; infinite for none), input units.
double face_point_distance(std::span<const Point> corners, const Point& p);

}  // namespace mvcs::core::depgraph
