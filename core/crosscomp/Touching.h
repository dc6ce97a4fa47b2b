// CrossComp's spatial filter (thesis ch. 5.6, Fig. 5.8; `mvcs compare --touching`): per
// workflow, the snapshots whose change from the one before touches a region, where the
// region reaches other workflows through the face labels (core/crosscomp/CrossComp.h).
//
// The region's labels are those of every face, in any snapshot of any workflow, within
// `radius` of `point` (input units; a face's distance is its nearest point's,
// distance::polygon_point_distance). Snapshot s (s >= 1) touches the region when it
// adds or deletes a face with one of those labels, or changes a corner position of one
// (same label, different corners). Pure; meshes are not owned.
#pragma once

#include <cstddef>
#include <vector>

#include "core/crosscomp/CrossComp.h"
#include "core/geometry/Vec3.h"

namespace mvcs::core::crosscomp {

// Indices into each workflow's snapshots, ascending.
std::vector<std::vector<size_t>> touching_snapshots(const std::vector<Workflow>& workflows, const Labels& labels,
                                                    const geometry::Vec3& point, double radius);

// The radius to use when none is given: 5% of the diagonal of every snapshot's bounding
// box (as `log --touching` takes 5% of its history's).
double default_touch_radius(const std::vector<Workflow>& workflows);

}  // namespace mvcs::core::crosscomp
