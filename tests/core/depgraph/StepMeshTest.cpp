// The meshes after each summary step: they rebuild the history's final mesh, and the
// strength of a change is the distance to what the step deleted.
#include <gtest/gtest.h>

#include "core/depgraph/Levels.h"
#include "core/depgraph/StepMesh.h"
#include "core/depgraph/Summarize.h"
#include "tests/core/depgraph/DeltaSequence.h"

namespace mvcs::core::depgraph {
namespace {

TEST(DepgraphStepMesh, StepsRebuildTheFinalMeshAndMarkWhatTheyAdded) {
  auto seq = test::delta_sequence("boxship", 0, 140, 2);
  auto fi = resolve_faces(seq.deltas);
  auto s = summarize(seq.deltas, fi);
  StepMeshes meshes(seq.deltas, fi);
  StepMesh last;
  for (const auto& step : level(s, 6)) {
    last = meshes.next(step);
    ASSERT_EQ(last.face_added.size(), last.mesh.face_count());
    ASSERT_EQ(last.vertex_added.size(), last.mesh.vertex_count());
    size_t added = 0;
    for (uint8_t a : last.face_added) added += a;
    EXPECT_EQ(added, last.stats.faces_added);
    if (!last.strength.empty()) {
      ASSERT_EQ(last.strength.size(), last.mesh.vertex_count());
      for (uint32_t v = 0; v < last.mesh.vertex_count(); ++v) {
        EXPECT_GE(last.strength[v], 0);
        if (!last.vertex_added[v]) EXPECT_EQ(last.strength[v], 0);
      }
    }
  }
  EXPECT_TRUE(test::faces_of(last.mesh) == seq.versions.back());
}

TEST(DepgraphStepMesh, StrengthIsTheDistanceToTheDeletedSurface) {
  // A unit square replaced by one a distance 2 above it.
  std::vector<Delta> deltas(2);
  auto square = [](DeltaFaces& d, double z, uint64_t key) {
    d.keys.push_back({key, key});
    d.corners.insert(d.corners.end(), {{0, 0, z}, {1, 0, z}, {1, 1, z}, {0, 1, z}});
    d.offsets.push_back(uint32_t(d.corners.size()));
  };
  square(deltas[0].added, 0, 1);
  square(deltas[1].deleted, 0, 1);
  square(deltas[1].added, 2, 2);
  auto fi = resolve_faces(deltas);
  StepMeshes meshes(deltas, fi);
  StepMesh first = meshes.next({0});
  EXPECT_TRUE(first.strength.empty());  // nothing deleted
  StepMesh second = meshes.next({1});
  ASSERT_EQ(second.mesh.vertex_count(), 4u);
  for (double d : second.strength) EXPECT_DOUBLE_EQ(d, 2.0);
}

}  // namespace
}  // namespace mvcs::core::depgraph
