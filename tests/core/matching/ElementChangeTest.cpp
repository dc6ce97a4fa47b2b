// The one notion of "this element changed" (core/matching/ElementChange.h): which value
// of a matched vertex or face differs, by value.
#include <gtest/gtest.h>

#include <limits>

#include "core/MeshFile.h"
#include "core/matching/ElementChange.h"

namespace mvcs::core::matching {
namespace {

Mesh ply(const std::string& vertex_props, const std::string& face_props, const std::string& body) {
  return read_mesh("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n" +
                       vertex_props + "element face 1\nproperty list uchar int vertex_indices\n" + face_props +
                       "end_header\n" + body,
                   MeshFormat::Ply, "t.ply");
}

TEST(ElementChange, ValuesCompareByValue) {
  EXPECT_TRUE(same_value(0.0, -0.0));
  EXPECT_TRUE(same_value(std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(same_value(1.0, 1.0 + 1e-15));
}

TEST(ElementChange, VertexPositionColourAndOtherColumns) {
  const std::string props = "property uchar red\nproperty float quality\n";
  Mesh a = ply(props, "", "0 0 0 10 1\n1 0 0 10 1\n0 1 0 10 1\n3 0 1 2\n");
  Mesh b = ply(props, "", "-0 0 0 10 1\n1 0 0 99 1\n0 1 0.5 10 2\n3 0 1 2\n");
  ElementChange c(a, b);
  EXPECT_FALSE(c.vertex(0, 0).any()) << "-0 is 0";
  VertexChange v1 = c.vertex(1, 1);
  EXPECT_TRUE(v1.colour);
  EXPECT_FALSE(v1.position || v1.columns);
  VertexChange v2 = c.vertex(2, 2);
  EXPECT_TRUE(v2.position && v2.columns);
  EXPECT_FALSE(v2.colour);
  // A column one mesh lacks is not compared; the scalar type does not matter.
  Mesh plain = ply("", "", "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_FALSE(ElementChange(a, plain).vertex(1, 1).any());
  Mesh wide = ply("property double red\nproperty double quality\n", "", "0 0 0 10 1\n1 0 0 10 1\n0 1 0 10 1\n3 0 1 2\n");
  EXPECT_FALSE(ElementChange(a, wide).vertex(1, 1).any());
}

TEST(ElementChange, FaceColumnsAndTexcoordsByValueWithRotation) {
  Mesh a = ply("", "property uchar red\nproperty int label\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 10 7\n");
  Mesh red = ply("", "property uchar red\nproperty int label\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 99 7\n");
  Mesh label = ply("", "property uchar red\nproperty int label\n", "0 0 0\n1 0 0\n0 1 0\n3 0 1 2 10 8\n");
  FaceChange fr = ElementChange(a, red).face(0, 0, 0);
  EXPECT_TRUE(fr.colour);
  EXPECT_FALSE(fr.columns || fr.texcoords);
  FaceChange fl = ElementChange(a, label).face(0, 0, 0);
  EXPECT_TRUE(fl.columns);
  EXPECT_FALSE(fl.colour);
  EXPECT_FALSE(ElementChange(a, a).face(0, 0, 0).any());

  // Texcoords through their pools, corners paired by the rotation.
  Mesh ta = read_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n", MeshFormat::Obj, "a.obj");
  Mesh tb = read_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 1\nvt -0 -0\nvt 1 0\nf 2/3 3/1 1/2\n", MeshFormat::Obj, "b.obj");
  // a's corner k (vertex k) is b's corner (k + 2) % 3.
  ElementChange t(ta, tb);
  EXPECT_FALSE(t.face(0, 0, 2).any()) << "same values, other pool order, -0 for 0";
  EXPECT_TRUE(t.face(0, 0, 0).texcoords);
  // Smoothing: no `s` is smoothing off.
  Mesh s0 = read_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\ns off\nf 1 2 3\n", MeshFormat::Obj, "s.obj");
  Mesh s1 = read_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\ns 1\nf 1 2 3\n", MeshFormat::Obj, "s.obj");
  Mesh none = read_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", MeshFormat::Obj, "n.obj");
  EXPECT_FALSE(ElementChange(none, s0).face(0, 0, 0).any());
  EXPECT_TRUE(ElementChange(none, s1).face(0, 0, 0).smoothing);
}

// Issue 13: a tolerance for normals and texcoords (absolute, per component); none by default.
TEST(ElementChange, NormalsAndTexcoordsWithinTheToleranceAreTheSame) {
  EXPECT_TRUE(same_value(1.0, 1.0005, 1e-3));
  EXPECT_FALSE(same_value(1.0, 1.002, 1e-3));
  EXPECT_FALSE(same_value(std::numeric_limits<double>::quiet_NaN(), 1.0, 1e9)) << "NaN only by value";
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  Mesh a = read_mesh(tri + "vt 0.5 0.5\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n", MeshFormat::Obj, "a.obj");
  Mesh near = read_mesh(tri + "vt 0.500004 0.5\nvn 0.0004 -0.0009 1\nf 1/1/1 2/1/1 3/1/1\n", MeshFormat::Obj, "b.obj");
  Mesh far_n = read_mesh(tri + "vt 0.5 0.5\nvn 0.002 0 1\nf 1/1/1 2/1/1 3/1/1\n", MeshFormat::Obj, "c.obj");
  Mesh far_t = read_mesh(tri + "vt 0.50002 0.5\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n", MeshFormat::Obj, "d.obj");
  const AttributeTolerance tol{1e-3, 1e-5};
  FaceChange exact = ElementChange(a, near).face(0, 0, 0);
  EXPECT_TRUE(exact.normals && exact.texcoords) << "exact by default: every caller unchanged";
  EXPECT_FALSE(ElementChange(a, near, tol).face(0, 0, 0).any());
  FaceChange n = ElementChange(a, far_n, tol).face(0, 0, 0);
  EXPECT_TRUE(n.normals);
  EXPECT_FALSE(n.texcoords);
  FaceChange t = ElementChange(a, far_t, tol).face(0, 0, 0);
  EXPECT_TRUE(t.texcoords);
  EXPECT_FALSE(t.normals);
  // Vertex columns named as normals or texcoords take the same tolerances; other columns
  // and positions stay exact.
  const std::string props = "property float nx\nproperty float ny\nproperty float nz\nproperty float u\nproperty float quality\n";
  Mesh pa = ply(props, "", "0 0 0 0 0 1 0.5 1\n1 0 0 0 0 1 0.5 1\n0 1 0 0 0 1 0.5 1\n3 0 1 2\n");
  Mesh pb = ply(props, "", "0 0 0 0.0005 0 1 0.500005 1\n1 0 0 0.002 0 1 0.5 1\n0 1 0 0 0 1 0.5 1.0001\n3 0 1 2\n");
  ElementChange pc(pa, pb, tol);
  EXPECT_FALSE(pc.vertex(0, 0).any());
  EXPECT_TRUE(pc.vertex(1, 1).columns) << "a normal 2e-3 off";
  EXPECT_TRUE(pc.vertex(2, 2).columns) << "quality is exact";
  EXPECT_TRUE(ElementChange(pa, pb).vertex(0, 0).columns);
}

}  // namespace
}  // namespace mvcs::core::matching
