// Which snapshots of two workflows of one task are at the same point of the task: a
// monotone alignment of their timelines, for inter-correspondence along the way and for
// cross-workflow scrubbing (Comparison::closest).
//
// The thesis (ch. 5.5) builds the inter-correspondence from the final states only, so a
// face that an artist creates and later deletes or rebuilds stays local to its workflow:
// midway, two artists who made the same extrusion share no label, the shared starting
// cube is the "closest" state of the other artist, and cross-workflow scrubbing stands
// still. mvcs also matches snapshots that are at the same point of the task. Which those
// are is found without labels, by dynamic time warping over a cheap shape signature of
// each snapshot (face count, surface area, bounds, area-weighted centroid): artists who
// follow one task grow their meshes through similar sizes and shapes in the same order,
// at their own pace and with their own detours.
//
// Pure functions over plain data; meshes are not owned and must outlive the calls.
#pragma once

#include <cstddef>
#include <vector>

#include "core/Mesh.h"
#include "core/geometry/Box.h"

namespace mvcs::core::crosscomp {

// A snapshot's shape in a few numbers (its own units).
struct ShapeSignature {
  double faces = 0;
  double area = 0;          // total face area
  geometry::Box bounds;     // of the vertices faces use
  geometry::Vec3 centroid{0, 0, 0};  // area-weighted centroid of the faces
};

ShapeSignature shape_signature(const Mesh& mesh);

// How unlike two signatures are: 0 for equal ones, symmetric, >= 0. The sum of the log
// ratios of face counts and areas and of the distances of the bounds' corners and the
// centroids relative to the two bounds' diagonals.
double signature_cost(const ShapeSignature& a, const ShapeSignature& b);

// Dynamic time warping: the monotone path from (0, 0) to (n-1, m-1), in steps of (1, 0),
// (0, 1) or (1, 1), of least summed cost (cost: n x m, row-major, finite, >= 0), and for
// each row i the column of its cheapest cell on the path (the earliest of equals).
// Non-decreasing in i. Empty when n or m is 0. O(n m) time and memory.
std::vector<size_t> align_timelines(const std::vector<double>& cost, size_t n, size_t m);

// For each snapshot of `a`, the snapshot of `b` at the same point of the task, by
// align_timelines over signature_cost.
std::vector<size_t> align_shapes(const std::vector<ShapeSignature>& a, const std::vector<ShapeSignature>& b);

}  // namespace mvcs::core::crosscomp
