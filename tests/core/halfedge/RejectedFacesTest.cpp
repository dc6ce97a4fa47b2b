// The faces OpenMesh's add_face refuses, each with its reason and the elements involved;
// meshes a halfedge structure holds (shared data, a plain bowtie) give none.
#include <gtest/gtest.h>

#include "core/MeshFile.h"
#include "core/halfedge/RejectedFaces.h"
#include "tests/SharedData.h"

namespace mvcs::core::halfedge {
namespace {

Mesh obj(const std::string& text) { return read_mesh(text, MeshFormat::Obj, "test.obj"); }

// Four triangles closing a fan around vertex 0 (1-based 1), then a fifth touching only it.
constexpr const char* kClosedFanAndBowtie =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 0 0 1\nv 0 1 1\n"
    "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\nf 1 6 7\n";

TEST(RejectedFaces, BowtieOnAClosedFan) {
  auto r = halfedge_rejected_faces(obj(kClosedFanAndBowtie));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].face, 4u);
  EXPECT_EQ(r[0].reason, Rejection::bowtie_vertex);
  EXPECT_EQ(r[0].vertex, 0u);
  EXPECT_STREQ(rejection_name(r[0].reason), "bowtie_vertex");
}

TEST(RejectedFaces, BowtieThatClosesAFanLast) {
  // The lone triangle first: the fan's last face cannot be linked in around vertex 0.
  auto r = halfedge_rejected_faces(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 0 0 1\nv 0 1 1\n"
                                       "f 1 6 7\nf 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\n"));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].face, 4u);
  EXPECT_EQ(r[0].reason, Rejection::bowtie_vertex);
  EXPECT_EQ(r[0].vertex, 0u);
}

TEST(RejectedFaces, InconsistentlyWoundPair) {
  // Faces 0 and 1 share edge 1-2 (0-based) and both run 1 -> 2.
  auto r = halfedge_rejected_faces(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 3 4\n"));
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].face, 1u);
  EXPECT_EQ(r[0].reason, Rejection::inconsistent_winding);
  EXPECT_EQ(r[0].edge, (std::array<uint32_t, 2>{1, 2}));
  EXPECT_EQ(r[0].neighbour, 0u);
}

TEST(RejectedFaces, ThirdFaceOnAnEdgeAndDegenerateFaces) {
  auto r = halfedge_rejected_faces(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                                       "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 1 1 2\nl 1 5\n"));
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[0].face, 2u);
  EXPECT_EQ(r[0].reason, Rejection::nonmanifold_edge);
  EXPECT_EQ(r[0].edge, (std::array<uint32_t, 2>{0, 1}));
  EXPECT_EQ(r[0].neighbour, 0u);
  EXPECT_EQ(r[1].face, 3u);
  EXPECT_EQ(r[1].reason, Rejection::repeated_vertex);
  EXPECT_EQ(r[1].vertex, 0u);
}

TEST(RejectedFaces, NoneOnMeshesAHalfedgeHolds) {
  // Two fans meeting at a vertex with room between them: OpenMesh links both.
  EXPECT_TRUE(halfedge_rejected_faces(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nf 1 2 3\nf 1 4 5\n")).empty());
  EXPECT_TRUE(halfedge_rejected_faces(Mesh{}).empty());
  for (const char* name : {"meshes/igl_cube.off", "meshes/c3d_spot.obj"}) {
    SCOPED_TRACE(name);
    EXPECT_TRUE(halfedge_rejected_faces(mvcs::test::load_mesh(name)).empty());
  }
}

}  // namespace
}  // namespace mvcs::core::halfedge
