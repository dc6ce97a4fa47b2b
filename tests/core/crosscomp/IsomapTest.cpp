#include "core/crosscomp/Isomap.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mvcs::core::crosscomp {
namespace {

// Points along a line: the geodesics are the distances, so the first axis gives them
// back and the others are flat.
TEST(Isomap, PointsOnALineKeepTheirDistances) {
  const size_t n = 30;
  std::vector<double> d(n * n);
  std::vector<size_t> group(n);
  for (size_t i = 0; i < n; ++i) {
    group[i] = i < n / 2 ? 0 : 1;
    for (size_t j = 0; j < n; ++j) d[i * n + j] = std::abs(double(i) - double(j));
  }
  auto p = isomap(d, group);
  ASSERT_EQ(p.size(), n);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = 0; j < n; ++j) EXPECT_NEAR(std::abs(p[i][0] - p[j][0]), d[i * n + j], 1e-6);
    EXPECT_NEAR(p[i][1], 0, 1e-6);
    EXPECT_NEAR(p[i][2], 0, 1e-6);
  }
}

// Two workflows far apart whose k nearest are all their own: the forced nearest of the
// other workflow joins them, so no geodesic is infinite and the workflows stay apart.
TEST(Isomap, ForcedNeighboursJoinEveryWorkflow) {
  const size_t n = 40;
  std::vector<double> d(n * n);
  std::vector<size_t> group(n);
  for (size_t i = 0; i < n; ++i) group[i] = i < 20 ? 0 : 1;
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      d[i * n + j] = i == j ? 0 : group[i] == group[j] ? 1 + 0.01 * std::abs(double(i) - double(j)) : 50;
  IsomapOptions o;
  o.threads = 1;
  auto a = isomap(d, group, o), b = isomap(d, group);
  EXPECT_EQ(a, b);  // the same whatever the threads
  for (const auto& x : a)
    for (double c : x) EXPECT_TRUE(std::isfinite(c));
  EXPECT_GT(std::abs(a[0][0] - a[39][0]), 40);
}

}  // namespace
}  // namespace mvcs::core::crosscomp
