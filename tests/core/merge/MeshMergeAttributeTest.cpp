// Attribute noise and attribute edits in the three-way merge (core/merge/MeshMerge.h):
// normals and texcoords within MergeOptions::tolerance are no edit, a side that changed
// only face values merges with the other side's moves there, and real overlaps (both
// moving the same vertices, both changing one face's normals differently) still conflict.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <set>

#include "core/MeshCheck.h"
#include "core/geometry/MeshBuilder.h"
#include "core/merge/MeshMerge.h"
#include "tests/SharedData.h"
#include "tests/core/merge/MergeTestMesh.h"

namespace mvcs::core::merge {
namespace {

using namespace test_mesh;  // P, pos, centroid
using test::load_mesh;



// The vertex of least (axis < 0) or greatest x.
P extreme_x(const Mesh& m, bool greatest) {
  uint32_t best = 0;
  for (uint32_t v = 1; v < m.vertex_count(); ++v)
    if ((m.positions[3 * v] > m.positions[3 * best]) == greatest) best = v;
  return pos(m, best);
}

bool near(const P& a, const P& c, double r) { return std::hypot(a[0] - c[0], a[1] - c[1], a[2] - c[2]) < r; }

// Vertices within r of c moved by `by` along z (positions only).
Mesh move(Mesh m, const P& c, double r, double by) {
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    if (near(pos(m, v), c, r)) m.positions[3 * v + 2] += by;
  return m;
}

// The faces with their centroid within r of c get normals of their own, each component
// shifted by `by` (the other faces keep the shared pool entries).
Mesh shift_normals(Mesh m, const P& c, double r, double by) {
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    if (!near(centroid(m, f), c, r)) continue;
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      const uint32_t n = m.corner_normals[k];
      for (int i = 0; i < 3; ++i) m.normals.push_back(m.normals[3 * n + i] + by);
      m.corner_normals[k] = uint32_t(m.normals.size() / 3 - 1);
    }
  }
  return m;
}

Mesh delete_faces(const Mesh& m, const P& c, double r) {
  geometry::MeshBuilder out(m);
  for (uint32_t f = 0; f < m.face_count(); ++f)
    if (near(centroid(m, f), c, r)) out.remove_face(f);
  return out.finish(geometry::MeshBuilder::Compaction::Unused);
}

size_t faces_near(const Mesh& m, const P& c, double r) {
  size_t n = 0;
  for (uint32_t f = 0; f < m.face_count(); ++f) n += near(centroid(m, f), c, r);
  return n;
}

// No face twice (by its corner set) and nothing dangling.
void expect_well_formed(const Mesh& m) {
  EXPECT_EQ(mesh_problem(m), "");
  std::set<std::vector<uint32_t>> seen;
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    std::vector<uint32_t> c(m.corner_vertices.begin() + m.face_offsets[f], m.corner_vertices.begin() + m.face_offsets[f + 1]);
    std::sort(c.begin(), c.end());
    EXPECT_TRUE(seen.insert(c).second) << "face " << f << " twice";
  }
}

// Faces as corner (position, normal) lists, in face order: for meshes of one layout.
std::vector<std::vector<double>> faces_with_normals(const Mesh& m) {
  std::vector<std::vector<double>> out;
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    std::vector<double> face;
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      P p = pos(m, m.corner_vertices[k]);
      face.insert(face.end(), p.begin(), p.end());
      for (int i = 0; i < 3; ++i) face.push_back(m.normals[3 * m.corner_normals[k] + i]);
    }
    out.push_back(std::move(face));
  }
  return out;
}

const char* kNoise = "merges/blender-noise-spot/";

TEST(MeshMergeAttributes, BlenderMergesAreClean) {
  // Theirs is Blender's round trip: every normal rounded to 4 decimals, an `o` line.
  Mesh base = load_mesh(std::string(kNoise) + "base.obj"), ours = load_mesh(std::string(kNoise) + "ours.obj"),
       theirs = load_mesh(std::string(kNoise) + "theirs.obj");
  MergeResult r = merge_meshes(base, ours, theirs);
  EXPECT_TRUE(r.clean()) << r.conflicts.size() << " conflicts";
  EXPECT_EQ(r.mesh.face_count(), base.face_count()) << "no face added twice";
  EXPECT_EQ(r.mesh.vertex_count(), base.vertex_count());
  expect_well_formed(r.mesh);
  // Both sides' moves, by index: neither side reordered the vertices.
  size_t from_ours = 0, from_theirs = 0;
  for (uint32_t v = 0; v < base.vertex_count(); ++v) {
    const P b = pos(base, v), m = pos(r.mesh, v), o = pos(ours, v), t = pos(theirs, v);
    if (o != b) from_ours += m == o;
    if (t != b) from_theirs += m == t;
    if (o == b && t == b) EXPECT_EQ(m, b);
  }
  EXPECT_GT(from_ours, 100u);
  EXPECT_GT(from_theirs, 100u);

  Mesh sbase = load_mesh("merges/blender-spot/base.obj"), sours = load_mesh("merges/blender-spot/ours.obj"),
       stheirs = load_mesh("merges/blender-spot/theirs.obj");
  MergeResult s = merge_meshes(sbase, sours, stheirs);
  EXPECT_TRUE(s.clean()) << s.conflicts.size() << " conflicts";
  EXPECT_EQ(s.mesh.face_count(), sours.face_count()) << "ours' extrusion added once, theirs moved faces";
  expect_well_formed(s.mesh);
  // Without the tolerance, Blender's re-export noise in theirs overlaps ours' extrusion.
  MergeOptions exact;
  exact.tolerance = {};
  EXPECT_FALSE(merge_meshes(sbase, sours, stheirs, exact).clean());
}

TEST(MeshMergeAttributes, MovingTheSameVerticesDifferentlyStillConflicts) {
  Mesh base = load_mesh(std::string(kNoise) + "base.obj"), ours = load_mesh(std::string(kNoise) + "ours.obj");
  const P low = extreme_x(base, false);
  Mesh theirs = move(base, low, 0.1, 0.01);  // where ours moved its vertices
  MergeResult r = merge_meshes(base, ours, theirs);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_GT(r.conflicts[0].base_faces, 0u);
  expect_well_formed(r.mesh);
}

TEST(MeshMergeAttributes, NormalsChangedByOneSideMergeWithTheOthersMoves) {
  Mesh base = load_mesh(std::string(kNoise) + "base.obj");
  const P c = extreme_x(base, true);
  const double r = 0.1;
  ASSERT_GT(faces_near(base, c, r), 10u);
  Mesh ours = move(base, c, r, 0.02);             // geometry
  Mesh theirs = shift_normals(base, c, r, 2e-3);  // attributes, beyond the tolerance, same faces
  for (auto [o, t] : {std::pair{&ours, &theirs}, std::pair{&theirs, &ours}}) {
    MergeResult m = merge_meshes(base, *o, *t);
    EXPECT_TRUE(m.clean());
    expect_well_formed(m.mesh);
    // Positions from the mover, normals from the other: both edits applied to base.
    EXPECT_EQ(faces_with_normals(m.mesh), faces_with_normals(move(theirs, c, r, 0.02)));
  }
}

TEST(MeshMergeAttributes, NormalsChangedByBothSidesDifferentlyConflict) {
  Mesh base = load_mesh(std::string(kNoise) + "base.obj");
  const P c = extreme_x(base, true);
  const double r = 0.1;
  Mesh up = shift_normals(base, c, r, 2e-3), down = shift_normals(base, c, r, -2e-3);
  MergeResult m = merge_meshes(base, up, down);
  ASSERT_EQ(m.conflicts.size(), 1u);
  EXPECT_EQ(m.conflicts[0].base_faces, faces_near(base, c, r));
  auto sorted = [](std::vector<std::vector<double>> faces) {
    std::sort(faces.begin(), faces.end());
    return faces;
  };
  EXPECT_EQ(sorted(faces_with_normals(m.mesh)), sorted(faces_with_normals(up))) << "the conflict took ours";
  expect_well_formed(m.mesh);
  // The same change on both sides is no conflict, and one within the tolerance no edit.
  EXPECT_TRUE(merge_meshes(base, up, up).clean());
  MergeResult small = merge_meshes(base, shift_normals(base, c, r, 5e-4), shift_normals(base, c, r, -4e-4));
  EXPECT_TRUE(small.clean());
  EXPECT_EQ(small.ours_groups + small.theirs_groups, 0u);
  // A tighter tolerance makes that a conflict.
  MergeOptions tight;
  tight.tolerance.normal = 1e-4;
  EXPECT_EQ(merge_meshes(base, shift_normals(base, c, r, 5e-4), shift_normals(base, c, r, -4e-4), tight)
                .conflicts.size(),
            1u);
}

TEST(MeshMergeAttributes, NormalsChangedWhereTheOtherSideDeletedConflict) {
  Mesh base = load_mesh(std::string(kNoise) + "base.obj");
  const P c = extreme_x(base, true);
  const double r = 0.1;
  MergeResult m = merge_meshes(base, delete_faces(base, c, r), shift_normals(base, c, r, 2e-3));
  ASSERT_EQ(m.conflicts.size(), 1u);
  EXPECT_EQ(m.mesh.face_count(), base.face_count() - faces_near(base, c, r)) << "ours' deletion taken";
  expect_well_formed(m.mesh);
}

}  // namespace
}  // namespace mvcs::core::merge
