// The similarity transform: Umeyama's fit with reflections, and how a transform reads.
#include "core/geometry/Similarity.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace mvcs::core::geometry {
namespace {

Similarity turn_about_x(double degrees, double scale, Vec3 t) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  Similarity m;
  m.rotation = {{{1, 0, 0}, {0, c, -s}, {0, s, c}}};
  m.scale = scale;
  m.translation = t;
  return m;
}

const std::vector<Vec3> kPoints = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}, {-2, 0.5, 0.25}};

std::vector<Vec3> moved(const Similarity& s, const std::vector<Vec3>& p) {
  std::vector<Vec3> q;
  for (const Vec3& x : p) q.push_back(s.apply(x));
  return q;
}

TEST(Similarity, FitRecoversATurnScaleAndMove) {
  const Similarity truth = turn_about_x(90, 0.01, {3, -1, 2});
  auto fit = fit_similarity(kPoints, moved(truth, kPoints));
  ASSERT_TRUE(fit);
  EXPECT_NEAR(fit->scale, 0.01, 1e-15);
  EXPECT_FALSE(fit->mirrored());
  for (const Vec3& p : kPoints) EXPECT_LT(distance(fit->apply(p), truth.apply(p)), 1e-14);
  auto r = read_similarity(*fit);
  EXPECT_EQ(r.mirror_axis, -1);
  EXPECT_NEAR(r.degrees, 90, 1e-9);
  EXPECT_NEAR(r.axis[0], 1, 1e-12);
}

TEST(Similarity, FitFindsAMirrorAndReadsItAsTheSimplestOne) {
  Similarity mirror_z;
  mirror_z.rotation = {{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}}};
  mirror_z.scale = 2.54;
  auto fit = fit_similarity(kPoints, moved(mirror_z, kPoints));
  ASSERT_TRUE(fit);
  EXPECT_TRUE(fit->mirrored());
  for (const Vec3& p : kPoints) EXPECT_LT(distance(fit->apply(p), mirror_z.apply(p)), 1e-13);
  auto r = read_similarity(*fit);
  EXPECT_EQ(r.mirror_axis, 2) << "a mirror in z, not a mirror in x and a half turn";
  EXPECT_NEAR(r.degrees, 0, 1e-6);
  EXPECT_NEAR(r.scale, 2.54, 1e-12);
  // Without reflections the best proper turn is no exact fit.
  auto proper = fit_similarity(kPoints, moved(mirror_z, kPoints), false);
  ASSERT_TRUE(proper);
  EXPECT_FALSE(proper->mirrored());
}

TEST(Similarity, PointsInOnePlaneFitTheTurnNotItsMirror) {
  const std::vector<Vec3> flat = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {3, 1, 0}};
  auto fit = fit_similarity(flat, moved(turn_about_x(40, 1, {0, 0, 0}), flat));
  ASSERT_TRUE(fit);
  EXPECT_FALSE(fit->mirrored());
  EXPECT_NEAR(read_similarity(*fit).degrees, 40, 1e-9);
}

TEST(Similarity, TooFewOrCollinearPointsFitNothing) {
  EXPECT_FALSE(fit_similarity(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}}, std::vector<Vec3>{{0, 0, 0}, {2, 0, 0}}));
  const std::vector<Vec3> line = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_FALSE(fit_similarity(line, line));
}

TEST(Similarity, MatrixAndIdentity) {
  const Similarity s = turn_about_x(90, 2, {1, 2, 3});
  auto m = s.matrix();
  EXPECT_NEAR(m[0], 2, 1e-15);
  EXPECT_NEAR(m[6], -2, 1e-15);
  EXPECT_EQ(m[3], 1);
  EXPECT_EQ(m[11], 3);
  EXPECT_EQ(m[15], 1);
  EXPECT_TRUE(is_identity(Similarity{}, 10, 0));
  EXPECT_FALSE(is_identity(s, 10, 1e-3));
}

}  // namespace
}  // namespace mvcs::core::geometry
