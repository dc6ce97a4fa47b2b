#include "core/depgraph/Summarize.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <set>

#include "core/depgraph/FaceInstances.h"
#include "core/depgraph/Levels.h"
#include "core/depgraph/StepStats.h"
#include "tests/core/depgraph/DeltaSequence.h"

namespace mvcs::core::depgraph {
namespace {

using test::Face;

// The properties every level must have: it partitions the deltas, no step comes before
// one it spatially depends on, and applying its steps in order rebuilds every face.
void expect_level_properties(const test::Sequence& seq, const FaceInstances& fi, const Summary& s, size_t n_steps) {
  size_t n = seq.deltas.size();
  auto steps = level(s, n_steps);
  ASSERT_EQ(steps.size(), std::clamp<size_t>(n_steps, 1, n));
  std::vector<uint32_t> flat;
  std::vector<size_t> where(n, SIZE_MAX);
  for (size_t k = 0; k < steps.size(); ++k)
    for (uint32_t d : steps[k]) {
      flat.push_back(d);
      where[d] = k;
    }
  std::sort(flat.begin(), flat.end());
  std::vector<uint32_t> all(n);
  std::iota(all.begin(), all.end(), 0u);
  ASSERT_EQ(flat, all) << "level " << n_steps << " does not partition the deltas";
  for (size_t i = 0; i < fi.size(); ++i)
    if (fi.creator[i] != kNoDelta && fi.deleter[i] != kNoDelta)
      ASSERT_LE(where[fi.creator[i]], where[fi.deleter[i]])
          << "level " << n_steps << ": delta " << fi.deleter[i] << " deletes a face of delta " << fi.creator[i]
          << " but comes first";
  std::multiset<Face> mesh;
  auto face = [&](uint32_t inst) {
    const auto& src = fi.source[inst];
    const auto& fs = src.added ? seq.deltas[src.delta].added : seq.deltas[src.delta].deleted;
    Face f;
    f.corners.assign(fs.corners.begin() + fs.offsets[src.face], fs.corners.begin() + fs.offsets[src.face + 1]);
    return f;
  };
  for (const auto& step : steps) {
    auto st = step_stats(seq.deltas, fi, step);
    for (uint32_t f : st.deleted) {
      auto it = mesh.find(face(f));
      ASSERT_NE(it, mesh.end()) << "level " << n_steps << ": a step deletes a face that is not there";
      mesh.erase(it);
    }
    for (uint32_t f : st.added) mesh.insert(face(f));
  }
  ASSERT_TRUE(mesh == seq.versions.back()) << "level " << n_steps << " does not rebuild the final mesh";
}

TEST(DepgraphSummarize, EveryLevelOfABoxshipStretchKeepsTheProperties) {
  auto seq = test::delta_sequence("boxship", 0, 140, 2);
  ASSERT_GT(seq.deltas.size(), 40u);
  auto fi = resolve_faces(seq.deltas);
  auto s = summarize(seq.deltas, fi);
  EXPECT_EQ(s.merges.size(), seq.deltas.size() - 1);
  for (size_t k = 1; k <= seq.deltas.size(); ++k) expect_level_properties(seq, fi, s, k);
}

TEST(DepgraphSummarize, ScoutTaskDisplayedLevelsKeepTheProperties) {
  for (const char* artist : {"scout-task/artist2", "scout-task/artist4"}) {
    auto seq = test::delta_sequence(artist, 0, 200);
    auto fi = resolve_faces(seq.deltas);
    auto s = summarize(seq.deltas, fi);
    for (size_t k : displayed_levels(seq.deltas.size())) expect_level_properties(seq, fi, s, k);
  }
}

TEST(DepgraphSummarize, InitialMeshIsHeldOutUntilTwoStepsRemain) {
  auto seq = test::delta_sequence("scout-task/artist1", 0, 142);
  auto s = summarize(seq.deltas);
  auto two = level(s, 2);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0], std::vector<uint32_t>{0});
  auto none = summarize(seq.deltas, SummaryOptions{{2, 1, 4, 14}, false});
  EXPECT_EQ(none.merges.size(), seq.deltas.size() - 1);
}

// Two separate parts edited alternately (the shark fins of Fig. 3.4): the summary
// reorders the edits so each part's edits form one step.
TEST(DepgraphSummarize, SpatiallyApartEditsAreReorderedIntoOneStepEach) {
  auto quad = [](double x, double z) {
    Face f;
    f.corners = {{x, 0, z}, {x + 1, 0, z}, {x + 1, 1, z}, {x, 1, z}};
    return f;
  };
  std::vector<Delta> deltas(5);
  test::append(deltas[0].added, quad(0, 0));
  test::append(deltas[0].added, quad(10, 0));
  // 1: left moves, 2: right moves, 3: left again, 4: right again.
  double zl = 0, zr = 0;
  for (int d = 1; d <= 4; ++d) {
    bool left = d % 2 == 1;
    double& z = left ? zl : zr;
    double x = left ? 0 : 10;
    test::append(deltas[d].deleted, quad(x, z));
    z += 0.25;
    test::append(deltas[d].added, quad(x, z));
  }
  auto s = summarize(deltas);
  auto three = level(s, 3);
  ASSERT_EQ(three.size(), 3u);
  std::set<std::vector<uint32_t>> got(three.begin(), three.end());
  EXPECT_TRUE(got.count({1, 3}) && got.count({2, 4}) && got.count({0})) << "steps were not grouped by part";
}

TEST(DepgraphSummarize, MergingCancelsAFaceOneAddsAndTheOtherDeletes) {
  auto seq = test::delta_sequence("boxship", 0, 30);
  auto fi = resolve_faces(seq.deltas);
  std::vector<uint32_t> all(seq.deltas.size());
  std::iota(all.begin(), all.end(), 0u);
  auto st = step_stats(seq.deltas, fi, all);
  EXPECT_EQ(st.faces_deleted, 0u);  // everything since the cube was made
  EXPECT_EQ(st.faces_added, seq.versions.back().size());
}

TEST(DepgraphLevels, DisplayedLevelsFollowTheThesis) {
  auto l = displayed_levels(200);
  std::set<size_t> got(l.begin(), l.end());
  for (size_t k : {200, 100, 50, 25, 12, 6, 3, 1}) EXPECT_TRUE(got.count(k)) << k;
  for (size_t k = 2; k <= 20; ++k) EXPECT_TRUE(got.count(k)) << k;
  for (size_t k = 21; k < 50; k += 2) EXPECT_TRUE(got.count(k)) << k;
  EXPECT_FALSE(got.count(22));
  EXPECT_FALSE(got.count(60));
  EXPECT_TRUE(std::is_sorted(l.rbegin(), l.rend()));
  EXPECT_EQ(displayed_levels(5), (std::vector<size_t>{5, 4, 3, 2, 1}));
}

}  // namespace
}  // namespace mvcs::core::depgraph
