// The faces OpenMesh's add_face refuses, each with its reason and the elements involved;
// meshes a halfedge structure holds (shared data, a plain bowtie) give none.
#include <gtest/gtest.h>

#include <ostream>

#include "core/MeshFile.h"
#include "core/halfedge/RejectedFaces.h"
#include "tests/SharedData.h"

namespace mvcs::core::halfedge {

// For readable failures (gtest finds it by argument-dependent lookup).
void PrintTo(const RejectedFace& r, std::ostream* os) {
  *os << "{face " << r.face << ", " << rejection_name(r.reason) << ", vertex " << r.vertex << ", edge " << r.edge[0]
      << "-" << r.edge[1] << ", neighbour " << (r.neighbour ? std::to_string(*r.neighbour) : "none") << "}";
}

namespace {

Mesh obj(const std::string& text) { return read_mesh(text, MeshFormat::Obj, "test.obj"); }

// Four triangles closing a fan around vertex 0 (1-based 1), then a fifth touching only it.
constexpr const char* kClosedFanAndBowtie =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 0 0 1\nv 0 1 1\n"
    "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\nf 1 6 7\n";

// What halfedge_rejected_faces(obj(text)) should return.
using Expected = std::vector<RejectedFace>;
RejectedFace bowtie(uint32_t face, uint32_t vertex) { return {face, Rejection::bowtie_vertex, vertex}; }
RejectedFace on_edge(uint32_t face, Rejection why, uint32_t from, uint32_t to, uint32_t neighbour) {
  return {face, why, 0, {from, to}, neighbour};
}

TEST(RejectedFaces, BowtieOnAClosedFan) {
  EXPECT_EQ(halfedge_rejected_faces(obj(kClosedFanAndBowtie)), Expected{bowtie(4, 0)});
  EXPECT_STREQ(rejection_name(Rejection::bowtie_vertex), "bowtie_vertex");
}

TEST(RejectedFaces, BowtieThatClosesAFanLast) {
  // The lone triangle first: the fan's last face cannot be linked in around vertex 0.
  EXPECT_EQ(halfedge_rejected_faces(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 0 0 1\nv 0 1 1\n"
                                        "f 1 6 7\nf 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\n")),
            Expected{bowtie(4, 0)});
}

TEST(RejectedFaces, InconsistentlyWoundPair) {
  // Faces 0 and 1 share edge 1-2 (0-based) and both run 1 -> 2.
  EXPECT_EQ(halfedge_rejected_faces(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 3 4\n")),
            Expected{on_edge(1, Rejection::inconsistent_winding, 1, 2, 0)});
}

TEST(RejectedFaces, ThirdFaceOnAnEdgeAndDegenerateFaces) {
  auto r = halfedge_rejected_faces(obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                                       "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 1 1 2\nf 1 2\nl 1 5\n"));
  EXPECT_EQ(r, (Expected{on_edge(2, Rejection::nonmanifold_edge, 0, 1, 0), {3, Rejection::repeated_vertex, 0},
                         {4, Rejection::too_few_corners}}));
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
