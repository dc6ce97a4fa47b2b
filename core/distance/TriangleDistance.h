// Exact Euclidean distances between triangles, points and polygons in 3D, for 3DFlow's
// spatial distance Dx (core/depgraph/Summarize.h), the strength of a summary step's
// change (core/depgraph/StepMesh.h) and spatial filtering (core/depgraph/SpatialFilter.h).
//
// Degenerate triangles (points and segments) are handled: a distance is always the least
// over the shapes' points. Polygons are their fan triangles (geometry::for_each_fan_triangle),
// so a polygon of one or two corners is a point or a segment. Units are the inputs'.
// A NaN coordinate makes a result NaN or leaves that triangle out of a minimum.
#pragma once

#include <span>

#include "core/geometry/Polygon.h"

namespace mvcs::core::distance {

using geometry::Triangle;
using geometry::Vec3;

// Zero when they touch or cross; else the least of the corner-to-triangle and
// edge-to-edge distances.
double triangle_distance(const Triangle& a, const Triangle& b);

// Squared distance from p to triangle t.
double point_triangle_distance2(const Vec3& p, const Triangle& t);

// Distance from p to the polygon with these corners; infinite for no corners.
double polygon_point_distance(std::span<const Vec3> corners, const Vec3& p);

// Least distance between two sets of triangles (each a triangulated polygon); infinite
// when either is empty.
double triangles_distance(std::span<const Triangle> a, std::span<const Triangle> b);

}  // namespace mvcs::core::distance
