// The geometry core's polygon functions and box on small polygons whose answers are known.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "core/geometry/Box.h"
#include "core/geometry/Polygon.h"

namespace mvcs::core::geometry {
namespace {

// A unit square in the z = 0 plane, counter-clockwise seen from +z, as a mesh face and
// as a list of points.
Mesh square_mesh() {
  Mesh m;
  m.positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
  m.corner_vertices = {0, 1, 2, 3};
  m.face_offsets = {0, 4};
  return m;
}
const std::vector<Vec3> kSquare{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};

TEST(GeometryPolygon, NewellNormalIsTwiceTheAreaAlongTheWinding) {
  EXPECT_EQ(newell_normal(kSquare), (Vec3{0, 0, 2}));
  EXPECT_EQ(newell_normal(square_mesh(), 0), (Vec3{0, 0, 2}));
  std::vector<Vec3> reversed(kSquare.rbegin(), kSquare.rend());
  EXPECT_EQ(newell_normal(reversed), (Vec3{0, 0, -2}));
  // Concave (an L of three unit squares): still the area.
  std::vector<Vec3> ell{{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {1, 2, 0}, {0, 2, 0}};
  EXPECT_EQ(newell_normal(ell), (Vec3{0, 0, 6}));
  EXPECT_EQ(normalized(newell_normal(ell)), (Vec3{0, 0, 1}));
}

TEST(GeometryPolygon, DegenerateFacesHaveNoNormal) {
  std::vector<Vec3> segment{{0, 0, 0}, {1, 0, 0}};
  EXPECT_TRUE(is_zero(newell_normal(segment)));
  EXPECT_TRUE(is_zero(normalized(newell_normal(segment))));
  std::vector<Vec3> nan_corner{{0, 0, 0}, {1, 0, 0}, {std::nan(""), 1, 0}};
  EXPECT_TRUE(is_zero(normalized(newell_normal(nan_corner))));  // no direction, not NaN
}

TEST(GeometryPolygon, CentroidAndAreaOfPolygonsPointsAndSegments) {
  EXPECT_EQ(centroid(kSquare), (Vec3{0.5, 0.5, 0}));
  EXPECT_EQ(centroid(square_mesh(), 0), (Vec3{0.5, 0.5, 0}));
  EXPECT_DOUBLE_EQ(area(kSquare), 1.0);
  EXPECT_DOUBLE_EQ(area(square_mesh(), 0), 1.0);
  std::vector<Vec3> segment{{0, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(area(segment), 0.0);
  EXPECT_EQ(centroid(std::span<const Vec3>{}), (Vec3{0, 0, 0}));
}

TEST(GeometryPolygon, FanTrianglesFromTheFirstCorner) {
  std::vector<std::array<uint32_t, 3>> got;
  auto collect = [&](uint32_t i, uint32_t j, uint32_t k) { got.push_back({i, j, k}); };
  for_each_fan_triangle(5, collect);
  EXPECT_EQ(got, (std::vector<std::array<uint32_t, 3>>{{0, 1, 2}, {0, 2, 3}, {0, 3, 4}}));
  got.clear();
  for_each_fan_triangle(2, collect);  // a segment: one degenerate triangle
  EXPECT_EQ(got, (std::vector<std::array<uint32_t, 3>>{{0, 1, 1}}));
  got.clear();
  for_each_fan_triangle(1, collect);
  EXPECT_EQ(got, (std::vector<std::array<uint32_t, 3>>{{0, 0, 0}}));
  got.clear();
  for_each_fan_triangle(0, collect);
  EXPECT_TRUE(got.empty());
}

TEST(GeometryBox, BoundsSkipNaNAndMeasureDistances) {
  Box b;
  EXPECT_TRUE(b.empty());
  EXPECT_EQ(b.diagonal(), 0.0);
  b.add(Vec3{0, 0, 0});
  b.add(Vec3{std::nan(""), 2, 0});
  b.add(Vec3{1, 1, 1});
  EXPECT_FALSE(b.empty());
  EXPECT_EQ(b.lo, (Vec3{0, 0, 0}));
  EXPECT_EQ(b.hi, (Vec3{1, 2, 1}));
  EXPECT_EQ(b.centre(), (Vec3{0.5, 1, 0.5}));
  EXPECT_DOUBLE_EQ(b.diagonal(), std::sqrt(6.0));
  Box far;
  far.add(Vec3{4, 2, 1});
  EXPECT_DOUBLE_EQ(distance(b, far), 3.0);
  EXPECT_EQ(distance2(b, Vec3{0.5, 0.5, 0.5}), 0.0);
  EXPECT_EQ(distance(b, Box{}), std::numeric_limits<double>::infinity());
  Box both = b;
  both.add(far);
  EXPECT_EQ(both.hi, (Vec3{4, 2, 1}));
  both.add(Box{});  // adding an empty box changes nothing
  EXPECT_EQ(both.lo, (Vec3{0, 0, 0}));
}

}  // namespace
}  // namespace mvcs::core::geometry
