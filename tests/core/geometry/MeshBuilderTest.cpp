// MeshBuilder: meshes assembled from a start mesh and other meshes' faces keep the start's
// order, carry every attribute of the faces they take, and read back as they are.
#include <gtest/gtest.h>

#include <set>

#include "core/MeshFile.h"
#include "core/geometry/MeshBuilder.h"
#include "tests/core/MeshTestSupport.h"

namespace mvcs::core::geometry {
namespace {

Mesh obj(const std::string& text) { return read_mesh(text, MeshFormat::Obj, "t.obj"); }

// Two quads with texcoords, normals, groups, a material, smoothing and a polyline.
const char* kStart =
    "mtllib a.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0 0\nv 2 1 0\nv 9 9 9\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n"
    "g left\nusemtl red\ns 1\nf 1/1/1 2/2/1 3/3/1 4/4/1\n"
    "g right\nf 2/1/1 5/2/1 6/3/1 3/4/1\n"
    "l 1 5\n";

// A triangle elsewhere with its own pools and names.
const char* kOther =
    "mtllib b.mtl\n"
    "v 5 5 5\nv 6 5 5\nv 5 6 5\n"
    "vt 0.5 0.5\nvt 0.25 0.75\n"
    "vn 1 0 0\n"
    "o thing\ng extra\nusemtl blue\ns 2\nf 1/2/1 2/1/1 3/2/1\n";

TEST(GeometryMeshBuilder, UntouchedStartComesBackAsItWas) {
  Mesh start = obj(kStart);
  MeshBuilder b(start);
  EXPECT_EQ(test::first_difference(b.finish(MeshBuilder::Compaction::Unused), start), "");
}

TEST(GeometryMeshBuilder, AddedFaceCarriesItsAttributesAndReadsBack) {
  Mesh start = obj(kStart), other = obj(kOther);
  MeshBuilder b(start);
  b.remove_face(0);
  std::vector<uint32_t> corners;
  for (uint32_t w = 0; w < 3; ++w) corners.push_back(b.add_vertex(other, w));
  b.add_face(other, 0, corners);
  b.add_face(other, 0, corners);  // the same pool entries again: not copied twice
  b.add_material_libraries(other);
  Mesh out = b.finish(MeshBuilder::Compaction::Unused);
  // Vertex 3 went with face 0; 0 is the polyline's and 6 was never used by a face: both stay.
  EXPECT_EQ(out.vertex_count(), 6u + 3u);
  EXPECT_EQ(position(out, 3), (Vec3{2, 0, 0}));  // the start's order, without the gap
  EXPECT_EQ(out.face_count(), 3u);
  EXPECT_EQ(out.texcoord_count(), 4u + 2u);
  EXPECT_EQ(out.normal_count(), 1u + 1u);
  EXPECT_EQ(out.names, (std::vector<std::string>{"right", "red", "thing", "extra", "blue"}));
  EXPECT_EQ(out.material_libraries, (std::vector<std::string>{"a.mtl", "b.mtl"}));
  EXPECT_EQ(out.face_smoothing, (std::vector<uint32_t>{1, 2, 2}));
  ASSERT_EQ(out.face_objects.size(), 3u);
  EXPECT_EQ(out.face_objects[0], kNone);  // before the first `o`
  EXPECT_EQ(out.names[out.face_objects[1]], "thing");
  ASSERT_EQ(out.polylines.size(), 1u);
  EXPECT_EQ(out.polylines[0].vertices, (std::vector<uint32_t>{0, 3}));
  EXPECT_TRUE(test::round_trips(out, "built"));
}

TEST(GeometryMeshBuilder, PolylinesKeepTheirVerticesAndCompactionOrders) {
  Mesh start = obj(kStart);
  {
    MeshBuilder b(start);
    b.remove_face(0);
    Mesh out = b.finish(MeshBuilder::Compaction::Unused);
    // Vertex 0 is a polyline's, so it stays; 3 only face 0 used.
    EXPECT_EQ(out.vertex_count(), 6u);
    EXPECT_EQ(out.polylines[0].vertices, (std::vector<uint32_t>{0, 3}));
    EXPECT_TRUE(test::round_trips(out, "unused"));
  }
  {
    MeshBuilder b(start);
    b.remove_face(0);
    b.remove_vertex(6);
    Mesh out = b.finish(MeshBuilder::Compaction::FirstUse);
    // By first use: face 1's corners 2 5 6 3 (1-based), then the polyline's 1 (and 5 again).
    EXPECT_EQ(out.vertex_count(), 5u);
    EXPECT_EQ(out.corner_vertices, (std::vector<uint32_t>{0, 1, 2, 3}));
    EXPECT_EQ(out.polylines[0].vertices, (std::vector<uint32_t>{4, 1}));
    EXPECT_EQ(out.positions[0], 1.0);
  }
  {
    MeshBuilder b(start);
    b.remove_face(0);
    EXPECT_EQ(b.finish().vertex_count(), start.vertex_count());  // Compaction::None
  }
}

TEST(GeometryMeshBuilder, ReplacedFaceKeepsItsPlaceAndSetVertexTakesValues) {
  Mesh start = obj(kStart), other = obj(kOther);
  MeshBuilder b(start);
  std::vector<uint32_t> corners{0, 1, 2};
  b.replace_face(0, other, 0, corners);
  b.set_vertex(6, other, 0);
  Mesh out = b.finish();
  EXPECT_EQ(out.face_count(), 2u);
  EXPECT_EQ(out.face_size(0), 3u);
  EXPECT_EQ(out.names[out.face_groups[0]], "extra");
  EXPECT_EQ(out.names[out.face_groups[1]], "right");
  EXPECT_EQ(position(out, 6), (Vec3{5, 5, 5}));
  EXPECT_TRUE(test::round_trips(out, "replaced"));
}

TEST(GeometryMeshBuilder, ColumnsComeFromTheSourceByName) {
  const char* ply_a =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nelement face 1\nproperty list uchar int vertex_indices\nproperty uchar red\n"
      "end_header\n0 0 0 10\n1 0 0 20\n0 1 0 30\n3 0 1 2 7\n";
  const char* ply_b =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nproperty uchar red\n"
      "end_header\n5 0 0\n6 0 0\n5 1 0\n3 0 1 2 99\n";
  Mesh a = read_mesh(ply_a, MeshFormat::Ply, "a.ply"), other = read_mesh(ply_b, MeshFormat::Ply, "b.ply");
  MeshBuilder b(a);
  std::vector<uint32_t> corners;
  for (uint32_t w = 0; w < 3; ++w) corners.push_back(b.add_vertex(other, w));
  b.add_face(other, 0, corners);
  b.set_vertex(0, other, 0);  // `other` has no vertex red: vertex 0 keeps its 10
  Mesh out = b.finish();
  EXPECT_EQ(out.vertex_columns[0].values, (std::vector<double>{10, 20, 30, 0, 0, 0}));
  EXPECT_EQ(out.face_columns[0].values, (std::vector<double>{7, 99}));
  EXPECT_EQ(position(out, 0), (Vec3{5, 0, 0}));
  EXPECT_TRUE(test::round_trips(out, "ply"));
}

TEST(GeometryMeshBuilder, BareFacesAndVertices) {
  Mesh empty;
  MeshBuilder b(empty);
  uint32_t v0 = b.add_vertex(Vec3{0, 0, 0}), v1 = b.add_vertex(Vec3{1, 0, 0}), v2 = b.add_vertex(Vec3{0, 1, 0});
  std::vector<uint32_t> corners{v0, v1, v2};
  b.add_face(corners);
  Mesh out = b.finish();
  EXPECT_EQ(out.vertex_count(), 3u);
  EXPECT_EQ(out.corner_vertices, corners);
  EXPECT_TRUE(out.corner_texcoords.empty());
  EXPECT_TRUE(out.face_groups.empty());
  EXPECT_EQ(b.result_vertex(v2), 2u);
}

}  // namespace
}  // namespace mvcs::core::geometry
