// Spatial filtering (`log --touching`): the steps the index finds near a point are
// exactly those a face-by-face search of each step's merged delta finds.
#include <gtest/gtest.h>

#include <random>

#include "core/depgraph/Levels.h"
#include "core/depgraph/SpatialFilter.h"
#include "core/depgraph/StepStats.h"
#include "core/depgraph/Summarize.h"
#include "core/distance/TriangleDistance.h"
#include "tests/core/depgraph/DeltaSequence.h"

namespace mvcs::core::depgraph {
namespace {

bool touches_by_search(const std::vector<Delta>& deltas, const FaceInstances& fi, const std::vector<uint32_t>& step,
                       const geometry::Vec3& p, double radius) {
  StepStats st = step_stats(deltas, fi, step);
  for (const auto* list : {&st.added, &st.deleted})
    for (uint32_t f : *list)
      if (distance::polygon_point_distance(fi.corners(deltas, f), p) <= radius) return true;
  return false;
}

TEST(DepgraphSpatialFilter, StepsNearAPointAreThoseAFullSearchFinds) {
  auto seq = test::delta_sequence("boxship", 0, 140, 2);
  ASSERT_GT(seq.deltas.size(), 20u);
  auto fi = resolve_faces(seq.deltas);
  auto s = summarize(seq.deltas, fi);
  geometry::Box all;
  for (const auto& d : seq.deltas)
    for (const auto& c : d.added.corners) all.add(c);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  size_t found = 0, checked = 0;
  for (int q = 0; q < 12; ++q) {
    geometry::Vec3 p;
    for (int k = 0; k < 3; ++k) p[k] = all.lo[k] + u(rng) * (all.hi[k] - all.lo[k]);
    const double radius = (0.02 + 0.1 * u(rng)) * all.diagonal();
    const auto near = faces_near(seq.deltas, fi, p, radius);
    for (size_t steps : {size_t(1), size_t(5), seq.deltas.size()})
      for (const auto& step : level(s, steps)) {
        bool want = touches_by_search(seq.deltas, fi, step, p, radius);
        EXPECT_EQ(step_changes_any(fi, step, near), want) << "query " << q << ", " << steps << " steps";
        found += want;
        ++checked;
      }
  }
  EXPECT_GT(found, 0u);
  EXPECT_LT(found, checked);
}

TEST(DepgraphSpatialFilter, FacesWithNonFiniteCornersAreStillMeasured) {
  std::vector<Delta> deltas(1);
  // A quad with one NaN corner: its fan triangle without it is still a surface.
  deltas[0].added.keys = {{1, 1}};
  deltas[0].added.corners = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {NAN, 1, 0}};
  deltas[0].added.offsets = {0, 4};
  auto fi = resolve_faces(deltas);
  EXPECT_EQ(faces_near(deltas, fi, {0.9, 0.2, 0.1}, 0.2), std::vector<uint32_t>{0});
  EXPECT_TRUE(faces_near(deltas, fi, {5, 5, 5}, 0.2).empty());
}

}  // namespace
}  // namespace mvcs::core::depgraph
