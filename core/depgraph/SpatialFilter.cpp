#include "core/depgraph/SpatialFilter.h"

#include <algorithm>
#include <cmath>

#include "core/distance/TriangleDistance.h"
#include "core/geometry/Polygon.h"
#include "core/spatial/PointIndex.h"

namespace mvcs::core::depgraph {

std::vector<uint32_t> faces_near(const std::vector<Delta>& deltas, const FaceInstances& faces,
                                 const geometry::Vec3& point, double radius) {
  // Candidates by centroid: a face within `radius` has its centroid within radius plus
  // its largest corner distance from it. The index leaves out non-finite centroids; those
  // faces are measured anyway.
  std::vector<geometry::Vec3> centroids(faces.size());
  std::vector<uint32_t> ids(faces.size()), unindexed;
  double reach = 0;
  for (uint32_t i = 0; i < faces.size(); ++i) {
    auto corners = faces.corners(deltas, i);
    centroids[i] = geometry::centroid(corners);
    ids[i] = i;
    if (!geometry::is_finite(centroids[i])) {
      unindexed.push_back(i);
      continue;
    }
    for (const geometry::Vec3& c : corners) reach = std::max(reach, geometry::distance(c, centroids[i]));
  }
  spatial::PointIndex index(std::move(centroids), std::move(ids));
  // Slack for rounding: the exact test below decides.
  const double search = (radius + reach) * (1 + 1e-9) + 1e-9 * (1 + geometry::norm(point));
  std::vector<uint32_t> near;
  auto test = [&](uint32_t i) {
    if (distance::polygon_point_distance(faces.corners(deltas, i), point) <= radius) near.push_back(i);
  };
  for (const auto& hit : index.within(point, search)) test(hit.id);
  for (uint32_t i : unindexed) test(i);
  std::sort(near.begin(), near.end());
  return near;
}

bool step_changes_any(const FaceInstances& faces, const std::vector<uint32_t>& step, const std::vector<uint32_t>& near) {
  std::vector<uint32_t> in(step.begin(), step.end());
  std::sort(in.begin(), in.end());
  auto contains = [&](uint32_t d) { return d != kNoDelta && std::binary_search(in.begin(), in.end(), d); };
  // The step's merged delta keeps an instance iff exactly one of its creator and deleter
  // is in the step (core/depgraph/StepStats.h).
  for (uint32_t i : near)
    if (contains(faces.creator[i]) != contains(faces.deleter[i])) return true;
  return false;
}

}  // namespace mvcs::core::depgraph
