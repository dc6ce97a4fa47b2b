// The distance core's exact triangle, point and polygon distances on shapes whose
// distances are known.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/distance/TriangleDistance.h"

namespace mvcs::core::distance {
namespace {

TEST(DistanceTriangles, TouchingCrossingAndApart) {
  Triangle a{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
  Triangle apart{{{0, 0, 2}, {1, 0, 2}, {0, 1, 2}}};
  Triangle cross{{{0.2, 0.2, -1}, {0.2, 0.2, 1}, {0.3, 0.25, 1}}};
  Triangle edge{{{2, 0, 0}, {3, 0, 0}, {2, 1, 0}}};
  EXPECT_DOUBLE_EQ(triangle_distance(a, apart), 2.0);
  EXPECT_DOUBLE_EQ(triangle_distance(a, cross), 0.0);
  EXPECT_DOUBLE_EQ(triangle_distance(a, edge), 1.0);
  Triangle diag{{{1, 1, 0}, {2, 2, 0}, {2, 1, 0}}};
  EXPECT_NEAR(triangle_distance(a, diag), std::sqrt(0.5), 1e-12);
}

TEST(DistanceTriangles, PointsAndSegmentsAreDegenerateTriangles) {
  Triangle a{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}};
  Triangle point{{{0, 0, 3}, {0, 0, 3}, {0, 0, 3}}};
  Triangle segment{{{2, -1, 0}, {2, 1, 0}, {2, 1, 0}}};
  EXPECT_DOUBLE_EQ(triangle_distance(a, point), 3.0);
  EXPECT_DOUBLE_EQ(triangle_distance(a, segment), 1.0);
  EXPECT_DOUBLE_EQ(point_triangle_distance2({0.25, 0.25, 2}, a), 4.0);  // above the inside
  EXPECT_DOUBLE_EQ(point_triangle_distance2({-1, -1, 0}, a), 2.0);      // nearest a corner
}

TEST(DistancePolygons, PolygonPointDistanceUsesEveryFanTriangle) {
  // An L-shaped hexagon: the point above its far arm is nearest the last fan triangles.
  std::vector<Vec3> ell{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  EXPECT_DOUBLE_EQ(polygon_point_distance(ell, {0.5, 1.75, 1}), 1.0);
  EXPECT_DOUBLE_EQ(polygon_point_distance(ell, {3, 0.5, 0}), 1.0);
  std::vector<Vec3> segment{{0, 0, 0}, {0, 0, 2}};
  EXPECT_DOUBLE_EQ(polygon_point_distance(segment, {1, 0, 1}), 1.0);
  EXPECT_EQ(polygon_point_distance({}, {0, 0, 0}), INFINITY);
  std::vector<Triangle> none;
  std::vector<Triangle> one{{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}}};
  std::vector<Triangle> two{{{{0, 0, 5}, {1, 0, 5}, {0, 1, 5}}}, {{{0, 0, 4}, {1, 0, 4}, {0, 1, 4}}}};
  EXPECT_DOUBLE_EQ(triangles_distance(one, two), 4.0);
  EXPECT_EQ(triangles_distance(one, none), INFINITY);
}

}  // namespace
}  // namespace mvcs::core::distance
