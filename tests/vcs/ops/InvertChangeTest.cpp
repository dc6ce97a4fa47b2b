// Inverting one version's face change on a later version, on real shared meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/MeshFile.h"
#include "objects/MeshRecords.h"
#include "vcs/ops/InvertChange.h"
#include "tests/ObjText.h"
#include "tests/SharedData.h"
#include "tests/core/MeshTestSupport.h"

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

// Lines of `text` with the 1-based lines in `drop` left out.
std::string without_lines(const std::string& text, const std::set<size_t>& drop) {
  std::string out, line;
  size_t n = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    line += text[i];
    if (text[i] != '\n') continue;
    if (!drop.count(++n)) out += line;
    line.clear();
  }
  return out + line;
}

// Six quads in a strip with texcoords, a normal, an object, groups, materials and
// smoothing groups, and a polyline (line 35); the faces are lines 25, 26, 29, 31, 33, 34.
const char* kStrip =
    "mtllib strip.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 3 0 0\nv 4 0 0\nv 5 0 0\nv 6 0 0\n"
    "v 0 1 0\nv 1 1 0\nv 2 1 0\nv 3 1 0\nv 4 1 0\nv 5 1 0\nv 6 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n"
    "o strip\ng left\nusemtl red\ns 1\n"
    "f 1/1/1 2/2/1 9/3/1 8/4/1\n"
    "f 2/1/1 3/2/1 10/3/1 9/4/1\n"
    "g right\ns 2\nf 3/1/1 4/2/1 11/3/1 10/4/1\n"
    "usemtl blue\nf 4/1/1 5/2/1 12/3/1 11/4/1\n"
    "s off\nf 5/1/1 6/2/1 13/3/1 12/4/1\n"
    "f 6/1/1 7/2/1 14/3/1 13/4/1\n"
    "l 1 14\n";

TEST_F(InvertChange, RestoredFacesKeepTheirAttributesAndTheResultReadsBackAsItIs) {
  const std::string strip = kStrip;
  core::Mesh parent = core::read_mesh(strip, core::MeshFormat::Obj, "strip.obj");
  ASSERT_EQ(parent.face_count(), 6u);
  // The commit deleted the second and fourth quads; later the last one went too.
  core::Mesh child = core::read_mesh(without_lines(strip, {26, 31}), core::MeshFormat::Obj, "strip.obj");
  core::Mesh current = core::read_mesh(without_lines(strip, {26, 31, 34}), core::MeshFormat::Obj, "strip.obj");
  ASSERT_EQ(child.face_count(), 4u);
  ASSERT_EQ(current.face_count(), 3u);
  InvertResult r = invert_change(parent, child, current, "strip.obj");
  ASSERT_TRUE(r.mesh) << r.why;
  EXPECT_EQ(r.faces_restored, 2u);
  // Same faces, by identity (positions, texcoords, normals, object, group, material and
  // smoothing state), as the parent without the last quad.
  core::Mesh expected = core::read_mesh(without_lines(strip, {34}), core::MeshFormat::Obj, "strip.obj");
  EXPECT_EQ(keys(*r.mesh), keys(expected));
  EXPECT_EQ(r.mesh->vertex_count(), current.vertex_count());  // reconnected
  EXPECT_TRUE(core::test::round_trips(*r.mesh, "reverted strip"));
}

TEST_F(InvertChange, StlResultNumbersItsVerticesAsAnStlFileDoes) {
  // Triangles (a, b, c) and (b, d, c); the commit added the first.
  const char* one = "solid s\nfacet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\n";
  const char* first = "facet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n";
  std::string parent_text = std::string(one) + "endsolid s\n";
  std::string child_text = std::string("solid s\n") + first + (one + 8) + "endsolid s\n";
  core::Mesh parent = core::read_mesh(parent_text, core::MeshFormat::Stl, "t.stl");
  core::Mesh child = core::read_mesh(child_text, core::MeshFormat::Stl, "t.stl");
  InvertResult r = invert_change(parent, child, child, "t.stl");
  ASSERT_TRUE(r.mesh) << r.why;
  EXPECT_EQ(r.faces_removed, 1u);
  EXPECT_EQ(keys(*r.mesh), keys(parent));
  EXPECT_TRUE(core::test::round_trips(*r.mesh, "reverted stl"));
}

TEST_F(InvertChange, OffWithoutItsOnlyColouredFaceHasNoColourColumn) {
  const std::string vertices = "0 0 0\n1 0 0\n1 1 0\n0 1 0\n";
  auto off = [&](const std::string& faces, int count) {
    return core::read_mesh("OFF\n4 " + std::to_string(count) + " 0\n" + vertices + faces, core::MeshFormat::Off, "t.off");
  };
  // The commit added a coloured face; later the other coloured face went.
  core::Mesh parent = off("3 0 1 2\n3 0 2 3 0 0 255\n", 2);
  core::Mesh child = off("3 0 1 2\n3 0 2 3 0 0 255\n3 1 2 3 255 0 0\n", 3);
  core::Mesh current = off("3 0 1 2\n3 1 2 3 255 0 0\n", 2);
  ASSERT_EQ(current.face_columns.size(), 1u);
  InvertResult r = invert_change(parent, child, current, "t.off");
  ASSERT_TRUE(r.mesh) << r.why;
  EXPECT_EQ(r.faces_removed, 1u);
  EXPECT_EQ(r.mesh->face_count(), 1u);
  EXPECT_TRUE(r.mesh->face_columns.empty());  // as reading the file gives it
  EXPECT_TRUE(core::test::round_trips(*r.mesh, "reverted off"));
}

}  // namespace
}  // namespace mvcs::vcs
