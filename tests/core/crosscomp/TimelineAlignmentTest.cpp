#include "core/crosscomp/TimelineAlignment.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/SharedData.h"

namespace mvcs::core::crosscomp {
namespace {

// |x_i - y_j| for two sequences of "task progress" values.
std::vector<double> progress_cost(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<double> c;
  for (double a : x)
    for (double b : y) c.push_back(std::abs(a - b));
  return c;
}

TEST(TimelineAlignment, AnArtistAtHalfThePaceIsMatchedStepByStep) {
  // The author makes one step per snapshot; the artist needs two for each.
  std::vector<double> author{0, 1, 2, 3, 4}, artist{0, 0, 1, 1, 2, 2, 3, 3, 4, 4};
  auto partner = align_timelines(progress_cost(author, artist), author.size(), artist.size());
  EXPECT_EQ(partner, (std::vector<size_t>{0, 2, 4, 6, 8}));  // the earliest of equals
  auto back = align_timelines(progress_cost(artist, author), artist.size(), author.size());
  EXPECT_EQ(back, (std::vector<size_t>{0, 0, 1, 1, 2, 2, 3, 3, 4, 4}));
}

TEST(TimelineAlignment, ADetourIsPassedOverAndThePathNeverRunsBack) {
  // The artist makes a mistake (progress jumps to 9) and undoes it; then an edit that is
  // nearer an earlier state of the author's (2.1 after 3) must still not pull back.
  std::vector<double> author{0, 1, 2, 3, 4, 5}, artist{0, 1, 9, 1, 2, 3, 2.1, 4, 5};
  auto partner = align_timelines(progress_cost(author, artist), author.size(), artist.size());
  ASSERT_EQ(partner.size(), author.size());
  for (size_t i = 1; i < partner.size(); ++i) EXPECT_GE(partner[i], partner[i - 1]);
  EXPECT_EQ(partner[1], 1u);
  EXPECT_EQ(partner[2], 4u);
  EXPECT_EQ(partner[5], 8u);
  EXPECT_TRUE(align_timelines({}, 0, 3).empty());
  EXPECT_EQ(align_timelines({0.5}, 1, 1), (std::vector<size_t>{0}));
}

TEST(TimelineAlignment, SignaturesOfOneShapeCostNothingAndGrowWithTheDifference) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  ShapeSignature s = shape_signature(cube);
  EXPECT_EQ(s.faces, double(cube.face_count()));
  EXPECT_GT(s.area, 0);
  EXPECT_EQ(signature_cost(s, s), 0);
  ShapeSignature bigger = s, moved = s, more = s;
  for (int k = 0; k < 3; ++k) bigger.bounds.hi[k] += bigger.bounds.extent()[k] * 0.5;
  bigger.area *= 1.5;
  for (int k = 0; k < 3; ++k) moved.centroid[k] += 0.1;
  more.faces *= 3;
  EXPECT_GT(signature_cost(s, bigger), 0);
  EXPECT_EQ(signature_cost(s, bigger), signature_cost(bigger, s));
  EXPECT_GT(signature_cost(s, moved), 0);
  EXPECT_GT(signature_cost(s, more), std::log(2.0));
  EXPECT_EQ(signature_cost(ShapeSignature{}, ShapeSignature{}), 0);
}

}  // namespace
}  // namespace mvcs::core::crosscomp
