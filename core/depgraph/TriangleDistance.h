// The exact Euclidean distance between two triangles in 3D (degenerate triangles, points
// and segments included): zero when they touch or cross, else the least of the
// corner-to-triangle and edge-to-edge distances.
#pragma once

#include <cstddef>

#include "core/depgraph/Delta.h"
#include "core/geometry/Polygon.h"

namespace mvcs::core::depgraph {

using Point = geometry::Vec3;
using geometry::Triangle;

double triangle_distance(const Triangle& a, const Triangle& b);

// Squared distance from p to triangle t.
double point_triangle_distance2(const Point& p, const Triangle& t);

// Distance from p to face f of a face list (its fan triangles; points and segments for
// faces of one or two corners), input units.
double face_point_distance(const DeltaFaces& faces, size_t f, const Point& p);

}  // namespace mvcs::core::depgraph
