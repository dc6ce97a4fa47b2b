// Merging across a transform: one side re-oriented or rescaled the whole asset, the other
// edited a part; the result is the edited part under the transform.
#include <gtest/gtest.h>

#include <cmath>

#include "core/merge/MeshMerge.h"
#include "tests/SharedData.h"

namespace mvcs::core::merge {
namespace {

using geometry::Similarity;
using geometry::Vec3;
using test::load_mesh;

Mesh moved(const Mesh& m, const Similarity& s) {
  Mesh out = m;
  for (uint32_t v = 0; v < m.vertex_count(); ++v) {
    Vec3 p = s.apply(geometry::position(m, v));
    for (int k = 0; k < 3; ++k) out.positions[3 * v + k] = p[k];
  }
  return out;
}

// Y-up to Z-up, centimetres to metres.
Similarity y_up_to_z_up_in_metres() {
  Similarity s;
  s.rotation = {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}};
  s.scale = 0.01;
  return s;
}

// Base with vertex 100 lifted and vertex 1500 pushed aside: an edit of two spots.
Mesh edited(const Mesh& base) {
  Mesh m = base;
  m.positions[3 * 100 + 1] += 0.05;
  m.positions[3 * 1500 + 0] -= 0.04;
  return m;
}

void expect_edit_under_transform(const MergeResult& r, const Mesh& base, const Similarity& s) {
  EXPECT_TRUE(r.clean());
  ASSERT_EQ(r.mesh.vertex_count(), base.vertex_count());
  ASSERT_EQ(r.mesh.face_count(), base.face_count());
  const Mesh want = moved(edited(base), s);
  double worst = 0;
  for (uint32_t v = 0; v < base.vertex_count(); ++v)
    worst = std::max(worst, geometry::distance(geometry::position(r.mesh, v), geometry::position(want, v)));
  EXPECT_LT(worst, 1e-12) << "every vertex where the edit, then the transform, puts it";
}

TEST(MergeAcrossTransforms, TheirsTurnedAndRescaledOursEditedIsClean) {
  const Mesh base = load_mesh("meshes/c3d_spot.obj");
  const Similarity s = y_up_to_z_up_in_metres();
  const Mesh theirs = moved(base, s);
  MergeResult r = merge_meshes(base, edited(base), theirs);
  ASSERT_TRUE(r.theirs_transform);
  EXPECT_FALSE(r.ours_transform);
  expect_edit_under_transform(r, base, s);
  // Where ours did not edit, the result has theirs' exact positions.
  EXPECT_EQ(geometry::position(r.mesh, 7), geometry::position(theirs, 7));
}

TEST(MergeAcrossTransforms, OursTurnedTheirsEditedIsClean) {
  const Mesh base = load_mesh("meshes/c3d_spot.obj");
  const Similarity s = y_up_to_z_up_in_metres();
  const Mesh ours = moved(base, s);
  MergeResult r = merge_meshes(base, ours, edited(base));
  ASSERT_TRUE(r.ours_transform);
  expect_edit_under_transform(r, base, s);
  EXPECT_EQ(geometry::position(r.mesh, 7), geometry::position(ours, 7));
}

TEST(MergeAcrossTransforms, DifferentTransformsOnTheTwoSidesConflictAndNameBoth) {
  const Mesh base = load_mesh("meshes/c3d_spot.obj");
  Similarity scale;
  scale.scale = 100;
  MergeResult r = merge_meshes(base, moved(base, y_up_to_z_up_in_metres()), moved(base, scale));
  EXPECT_FALSE(r.clean());
  ASSERT_TRUE(r.ours_transform);
  ASSERT_TRUE(r.theirs_transform);
  EXPECT_NEAR(r.ours_transform->scale, 0.01, 1e-12);
  EXPECT_NEAR(r.theirs_transform->scale, 100, 1e-9);
}

TEST(MergeAcrossTransforms, WithoutAlignmentATransformIsAnEditOfEveryVertex) {
  const Mesh base = load_mesh("meshes/c3d_spot.obj");
  MergeOptions o;
  o.match.align.enabled = false;
  MergeResult r = merge_meshes(base, edited(base), moved(base, y_up_to_z_up_in_metres()), o);
  EXPECT_FALSE(r.clean());
  EXPECT_FALSE(r.theirs_transform);
}

}  // namespace
}  // namespace mvcs::core::merge
