// Inverting one version's face change on a later version, on real shared meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/MeshFile.h"
#include "objects/MeshRecords.h"
#include "vcs/ops/InvertChange.h"
#include "tests/ObjText.h"
#include "tests/SharedData.h"

namespace mvcs::vcs {
namespace {

// The mesh's vertices (all of them) and the faces not in `drop`, as an OBJ, parsed.
core::Mesh obj_without(const core::Mesh& m, const std::set<size_t>& drop, const std::string& extra = "") {
  return core::read_mesh(test::obj_text(m, drop) + extra, core::MeshFormat::Obj, "t.obj");
}

std::multiset<std::pair<uint64_t, uint64_t>> keys(const core::Mesh& m) {
  std::multiset<std::pair<uint64_t, uint64_t>> s;
  for (const auto& k : objects::face_keys(m)) s.insert({k.high, k.low});
  return s;
}

class InvertChange : public ::testing::Test {
 protected:
  void SetUp() override { base = test::load_mesh("meshes/c3d_suzanne.obj"); }
  core::Mesh base;
};

TEST_F(InvertChange, RestoresDeletedFacesOnALaterVersionReusingItsVertices) {
  core::Mesh parent = obj_without(base, {});
  core::Mesh child = obj_without(base, {0, 1, 2, 3, 4});        // the commit deleted 5 faces
  core::Mesh current = obj_without(base, {0, 1, 2, 3, 4, 300, 301});  // later, 2 more went
  InvertResult r = invert_change(parent, child, current, "monkey.obj");
  ASSERT_TRUE(r.mesh) << r.why;
  EXPECT_EQ(r.faces_restored, 5u);
  EXPECT_EQ(r.faces_removed, 0u);
  EXPECT_EQ(keys(*r.mesh), keys(obj_without(base, {300, 301})));
  EXPECT_EQ(r.mesh->vertex_count(), current.vertex_count());  // reconnected, no new vertices
}

TEST_F(InvertChange, RemovesAddedFacesAndTheVerticesOnlyTheyUsed) {
  // The commit added a separate triangle with three new vertices.
  std::string tri = "v 10 0 0\nv 11 0 0\nv 10 1 0\nf " + std::to_string(base.vertex_count() + 1) + " " +
                    std::to_string(base.vertex_count() + 2) + " " + std::to_string(base.vertex_count() + 3) + "\n";
  core::Mesh parent = obj_without(base, {});
  core::Mesh child = obj_without(base, {}, tri);
  core::Mesh current = obj_without(base, {7, 8}, tri);  // later, two old faces went
  InvertResult r = invert_change(parent, child, current, "monkey.obj");
  ASSERT_TRUE(r.mesh) << r.why;
  EXPECT_EQ(r.faces_removed, 1u);
  EXPECT_EQ(keys(*r.mesh), keys(obj_without(base, {7, 8})));
  EXPECT_EQ(r.mesh->vertex_count(), base.vertex_count());
}

TEST_F(InvertChange, RefusesWhenAddedFacesAreGone) {
  core::Mesh parent = obj_without(base, {0});
  core::Mesh child = obj_without(base, {});     // added face 0
  core::Mesh current = obj_without(base, {0});  // face 0 was deleted since
  InvertResult r = invert_change(parent, child, current, "monkey.obj");
  EXPECT_FALSE(r.mesh);
  EXPECT_NE(r.why.find("monkey.obj: 1 of the faces the commit added are gone"), std::string::npos) << r.why;
}

TEST_F(InvertChange, NothingChangedSinceGivesTheParentsFaces) {
  core::Mesh parent = obj_without(base, {10, 11, 12});
  core::Mesh child = obj_without(base, {20, 21});
  InvertResult r = invert_change(parent, child, child, "monkey.obj");
  ASSERT_TRUE(r.mesh) << r.why;
  EXPECT_EQ(keys(*r.mesh), keys(parent));
}

}  // namespace
}  // namespace mvcs::vcs
