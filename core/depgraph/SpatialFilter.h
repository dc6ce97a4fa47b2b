// Spatial filtering of a history (thesis ch. 2.5 and 3.5, `mvcs log --touching`): the
// summary steps that change faces near a point.
#pragma once

#include <cstdint>
#include <vector>

#include "core/depgraph/Delta.h"
#include "core/depgraph/FaceInstances.h"
#include "core/geometry/Vec3.h"

namespace mvcs::core::depgraph {

// The face instances within `radius` of `point` (input units; a face's distance is that
// of its nearest point, its fan triangles' for a polygon), ascending. Faces with
// non-finite corners are measured like the others.
std::vector<uint32_t> faces_near(const std::vector<Delta>& deltas, const FaceInstances& faces,
                                 const geometry::Vec3& point, double radius);

// Whether `step` (delta indices, no repeats) adds or deletes, after the cancels within it,
// one of the instances `near` (as faces_near() returns them).
bool step_changes_any(const FaceInstances& faces, const std::vector<uint32_t>& step, const std::vector<uint32_t>& near);

}  // namespace mvcs::core::depgraph
