// The spatial index: nearest, radius and branch-and-bound queries against brute force.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/spatial/PointIndex.h"

namespace mvcs::core::spatial {
namespace {

std::vector<Vec3> random_points(size_t n, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<Vec3> p(n);
  for (auto& x : p) x = {u(rng), u(rng), u(rng)};
  return p;
}

std::vector<uint32_t> ids_from(uint32_t first, size_t n) {
  std::vector<uint32_t> ids(n);
  for (size_t i = 0; i < n; ++i) ids[i] = first + uint32_t(i);
  return ids;
}

TEST(SpatialPointIndex, NearestAndWithinAgreeWithBruteForce) {
  auto points = random_points(2000, 3);
  PointIndex index(points, ids_from(100, points.size()));
  EXPECT_EQ(index.size(), points.size());
  for (const Vec3& q : random_points(50, 4)) {
    std::vector<std::pair<double, uint32_t>> all;
    for (size_t i = 0; i < points.size(); ++i) all.push_back({geometry::distance(q, points[i]), uint32_t(100 + i)});
    std::sort(all.begin(), all.end());
    auto hits = index.nearest(q, 7);
    ASSERT_EQ(hits.size(), 7u);
    for (size_t i = 0; i < hits.size(); ++i) {
      EXPECT_EQ(hits[i].id, all[i].second);
      EXPECT_DOUBLE_EQ(hits[i].distance, all[i].first);
    }
    auto near = index.within(q, 0.2);
    std::vector<uint32_t> got, want;
    for (const auto& h : near) got.push_back(h.id);
    for (const auto& [d, id] : all)
      if (d < 0.2) want.push_back(id);
    std::sort(got.begin(), got.end());
    std::sort(want.begin(), want.end());
    EXPECT_EQ(got, want);
  }
}

TEST(SpatialPointIndex, NonFinitePointsAndQueriesFindNothing) {
  std::vector<Vec3> points{{0, 0, 0}, {NAN, 0, 0}, {1, 0, 0}, {INFINITY, 0, 0}};
  PointIndex index(points, {0, 1, 2, 3});
  EXPECT_EQ(index.size(), 2u);
  auto hits = index.nearest({0.9, 0, 0}, 10);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_EQ(hits[0].id, 2u);
  EXPECT_EQ(hits[1].id, 0u);
  EXPECT_TRUE(index.nearest({NAN, 0, 0}, 3).empty());
  EXPECT_TRUE(index.within({0, NAN, 0}, 5).empty());
  PointIndex none({}, {});
  EXPECT_TRUE(none.nearest({0, 0, 0}, 1).empty());
}

TEST(SpatialPointIndex, SearchShrinksItsBoundAndStopsWhenAsked) {
  auto points = random_points(3000, 5);
  PointIndex index(points, ids_from(0, points.size()));
  const Vec3 q{0.1, -0.2, 0.3};
  // The nearest point by shrinking the bound to each better hit.
  double best = INFINITY;
  uint32_t best_id = 0;
  size_t offered = 0;
  index.search(q, 4.0, [&](uint32_t id, double d2) {
    ++offered;
    if (d2 < best) best = d2, best_id = id;
    return best;
  });
  EXPECT_EQ(best_id, index.nearest(q, 1)[0].id);
  EXPECT_LT(offered, points.size() / 4);  // whole cells were skipped
  size_t calls = 0;
  index.search(q, 4.0, [&](uint32_t, double) { return ++calls == 3 ? -1.0 : 4.0; });
  EXPECT_EQ(calls, 3u);
}

}  // namespace
}  // namespace mvcs::core::spatial
