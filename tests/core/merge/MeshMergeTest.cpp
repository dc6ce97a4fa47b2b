// The three-way merge core on shared meshes, with edits whose merged answer is known:
// apart edits merge, identical edits do not conflict, overlapping edits conflict, seams
// stay distinct and attributes travel with their faces.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>

#include "core/MeshCheck.h"
#include "core/MeshFile.h"
#include "core/geometry/MeshBuilder.h"
#include "core/merge/MeshMerge.h"
#include "tests/SharedData.h"
#include "tests/core/merge/MergeTestMesh.h"

namespace mvcs::core::merge {
namespace {

using test::load_mesh;
using test_mesh::centroid;
using test_mesh::P;
using test_mesh::pos;

double dist(const P& a, const P& b) { return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]); }
double diagonal(const Mesh& m) {
  P lo = pos(m, 0), hi = lo;
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], m.positions[3 * v + i]), hi[i] = std::max(hi[i], m.positions[3 * v + i]);
  return dist(lo, hi);
}

// Vertices within r of c pushed outwards from c (positions only).
Mesh sculpt(Mesh m, const P& c, double r) {
  for (uint32_t v = 0; v < m.vertex_count(); ++v) {
    double d = dist(pos(m, v), c);
    if (d >= r) continue;
    for (int i = 0; i < 3; ++i) m.positions[3 * v + i] += 0.1 * (r - d) * (i == 2 ? 1.0 : 0.5);
  }
  return m;
}

// Per-face states (o, g, usemtl, s) for faces made from `from` (an old face per new one).
void carry_face_states(const Mesh& m, Mesh& out, const std::vector<uint32_t>& from) {
  for (auto member : {&Mesh::face_objects, &Mesh::face_groups, &Mesh::face_materials, &Mesh::face_smoothing}) {
    (out.*member).clear();
    if ((m.*member).empty()) continue;
    for (uint32_t f : from) (out.*member).push_back((m.*member)[f]);
  }
  ASSERT_TRUE(m.face_columns.empty());
}

// Faces with their centroid within r of c removed, with the vertices only they used.
// Attributes of the remaining faces are kept.
Mesh delete_faces(const Mesh& m, const P& c, double r) {
  geometry::MeshBuilder out(m);
  for (uint32_t f = 0; f < m.face_count(); ++f)
    if (dist(centroid(m, f), c) < r) out.remove_face(f);
  return out.finish(geometry::MeshBuilder::Compaction::Unused);
}

// Faces with their centroid within r of c split into a fan around a new centre vertex;
// the centre gets a new texcoord, the mean of the face's (when it has them).
Mesh poke(const Mesh& m, const P& c, double r) {
  Mesh out = m;
  out.face_offsets = {0};
  out.corner_vertices.clear();
  out.corner_texcoords.clear();
  out.corner_normals.clear();
  std::vector<uint32_t> from;
  const bool tex = !m.corner_texcoords.empty(), nor = !m.corner_normals.empty();
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    const uint32_t b = m.face_offsets[f], n = m.face_size(f);
    if (dist(centroid(m, f), c) >= r) {
      for (uint32_t k = b; k < b + n; ++k) {
        out.corner_vertices.push_back(m.corner_vertices[k]);
        if (tex) out.corner_texcoords.push_back(m.corner_texcoords[k]);
        if (nor) out.corner_normals.push_back(m.corner_normals[k]);
      }
      out.face_offsets.push_back(uint32_t(out.corner_vertices.size()));
      from.push_back(f);
      continue;
    }
    P ce = centroid(m, f);
    uint32_t centre = uint32_t(out.vertex_count());
    out.positions.insert(out.positions.end(), ce.begin(), ce.end());
    uint32_t tc = kNone;
    if (tex) {
      tc = uint32_t(out.texcoord_count());
      for (int i = 0; i < out.texcoord_dim; ++i) {
        double s = 0;
        for (uint32_t k = b; k < b + n; ++k) s += m.texcoords[m.corner_texcoords[k] * m.texcoord_dim + i];
        out.texcoords.push_back(s / n);
      }
    }
    for (uint32_t k = 0; k < n; ++k) {
      uint32_t c0 = b + k, c1 = b + (k + 1) % n;
      out.corner_vertices.insert(out.corner_vertices.end(), {m.corner_vertices[c0], m.corner_vertices[c1], centre});
      if (tex) out.corner_texcoords.insert(out.corner_texcoords.end(), {m.corner_texcoords[c0], m.corner_texcoords[c1], tc});
      if (nor) out.corner_normals.insert(out.corner_normals.end(), {m.corner_normals[c0], m.corner_normals[c1], m.corner_normals[c0]});
      out.face_offsets.push_back(uint32_t(out.corner_vertices.size()));
      from.push_back(f);
    }
  }
  carry_face_states(m, out, from);
  return out;
}

// A face as the cycle of (position, texcoord value) of its corners, rotated to its least.
using Corner = std::array<double, 6>;
using FaceKey = std::vector<Corner>;
FaceKey face_key(const Mesh& m, uint32_t f) {
  FaceKey key;
  for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
    P p = pos(m, m.corner_vertices[k]);
    Corner c{p[0], p[1], p[2], -1, -1, -1};
    if (!m.corner_texcoords.empty() && m.corner_texcoords[k] != kNone)
      for (int i = 0; i < m.texcoord_dim; ++i) c[3 + i] = m.texcoords[m.corner_texcoords[k] * m.texcoord_dim + i];
    key.push_back(c);
  }
  std::rotate(key.begin(), std::min_element(key.begin(), key.end()), key.end());
  return key;
}

// The same mesh whatever the order: faces (with texcoords), vertex positions and each
// vertex's own faces, so twins at one position must keep their own faces.
::testing::AssertionResult same_mesh(const Mesh& a, const Mesh& b) {
  auto faces = [](const Mesh& m) {
    std::multiset<FaceKey> s;
    for (uint32_t f = 0; f < m.face_count(); ++f) s.insert(face_key(m, f));
    return s;
  };
  auto stars = [](const Mesh& m) {
    std::vector<std::vector<FaceKey>> around(m.vertex_count());
    for (uint32_t f = 0; f < m.face_count(); ++f) {
      std::set<uint32_t> vs(m.corner_vertices.begin() + m.face_offsets[f], m.corner_vertices.begin() + m.face_offsets[f + 1]);
      for (uint32_t v : vs) around[v].push_back(face_key(m, f));
    }
    std::multiset<std::pair<P, std::vector<FaceKey>>> s;
    for (uint32_t v = 0; v < m.vertex_count(); ++v) {
      std::sort(around[v].begin(), around[v].end());
      s.insert({pos(m, v), around[v]});
    }
    return s;
  };
  if (a.vertex_count() != b.vertex_count() || a.face_count() != b.face_count())
    return ::testing::AssertionFailure() << a.vertex_count() << " v " << a.face_count() << " f vs " << b.vertex_count()
                                         << " v " << b.face_count() << " f";
  if (faces(a) != faces(b)) return ::testing::AssertionFailure() << "faces differ";
  if (stars(a) != stars(b)) return ::testing::AssertionFailure() << "vertex stars differ";
  return ::testing::AssertionSuccess();
}

// What every merge output must be: valid indices, no orphaned vertex, no face twice.
void expect_well_formed(const Mesh& m) {
  EXPECT_EQ(mesh_problem(m), "");
  std::vector<uint8_t> used(m.vertex_count(), 0);
  for (uint32_t v : m.corner_vertices) used[v] = 1;
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0) << "orphaned vertices";
  std::set<std::vector<uint32_t>> seen;
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    std::vector<uint32_t> c(m.corner_vertices.begin() + m.face_offsets[f], m.corner_vertices.begin() + m.face_offsets[f + 1]);
    std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
    EXPECT_TRUE(seen.insert(c).second) << "face " << f << " twice";
  }
  EXPECT_NO_THROW(read_mesh(write_mesh(m), m.format, "merged"));
}

// Two centres far apart on the mesh, and one near the first.
struct Spots {
  P a, b, near_a;
  double r;
};
Spots spots(const Mesh& m) {
  Spots s;
  s.r = 0.1 * diagonal(m);
  s.a = pos(m, 0);
  double best = 0;
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    if (double d = dist(pos(m, v), s.a); d > best) best = d, s.b = pos(m, v);
  double gap = 1e300;
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    if (double d = std::abs(dist(pos(m, v), s.a) - s.r); d < gap) gap = d, s.near_a = pos(m, v);
  return s;
}

TEST(MeshMerge, ApartEditsBothApply) {
  Mesh base = load_mesh("meshes/c3d_spot.obj");
  Spots s = spots(base);
  struct Case {
    const char* name;
    Mesh ours, theirs, expected;
  };
  std::vector<Case> cases;
  cases.push_back({"sculpt+delete", sculpt(base, s.a, s.r), delete_faces(base, s.b, s.r),
                   delete_faces(sculpt(base, s.a, s.r), s.b, s.r)});
  cases.push_back({"poke+sculpt", poke(base, s.a, s.r), sculpt(base, s.b, s.r), sculpt(poke(base, s.a, s.r), s.b, s.r)});
  cases.push_back({"delete+poke", delete_faces(base, s.a, s.r), poke(base, s.b, s.r),
                   poke(delete_faces(base, s.a, s.r), s.b, s.r)});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    MergeResult r = merge_meshes(base, c.ours, c.theirs);
    EXPECT_TRUE(r.clean()) << r.conflicts.size() << " conflicts";
    EXPECT_GE(r.ours_groups, 1u);
    EXPECT_GE(r.theirs_groups, 1u);
    EXPECT_TRUE(same_mesh(r.mesh, c.expected));
    expect_well_formed(r.mesh);
    // Symmetric: swapping the sides gives the same mesh.
    EXPECT_TRUE(same_mesh(merge_meshes(base, c.theirs, c.ours).mesh, c.expected));
  }
}

// A colour edit alone is an edit: it merges with an edit elsewhere, conflicts with a
// different colour on the same vertices, and is no conflict when both chose the same.
TEST(MeshMerge, VertexColourEditsAreEdits) {
  Mesh base = load_mesh("meshes/c3d_spot.obj");
  Column red;
  red.name = "red";
  red.type = ScalarType::UInt8;
  red.values.assign(base.vertex_count(), 100);
  base.vertex_columns.push_back(red);
  Spots s = spots(base);
  auto painted = [&](Mesh m, double value) {
    for (uint32_t v = 0; v < m.vertex_count(); ++v)
      if (dist(pos(m, v), s.a) < s.r) m.vertex_columns[0].values[v] = value;
    return m;
  };
  Mesh ours = painted(base, 200), theirs = sculpt(base, s.b, s.r);
  MergeResult r = merge_meshes(base, ours, theirs);
  EXPECT_TRUE(r.clean());
  EXPECT_GE(r.ours_groups, 1u);
  Mesh expected = painted(theirs, 200);
  ASSERT_EQ(r.mesh.vertex_columns.size(), 1u);
  EXPECT_EQ(r.mesh.vertex_columns[0].values, expected.vertex_columns[0].values);
  EXPECT_EQ(r.mesh.positions, expected.positions);
  MergeResult both = merge_meshes(base, ours, painted(base, 50));
  EXPECT_EQ(both.conflicts.size(), 1u) << "two colours for one vertex must conflict";
  MergeResult same = merge_meshes(base, ours, painted(base, 200));
  EXPECT_TRUE(same.clean());
  EXPECT_EQ(same.mesh.vertex_columns[0].values, ours.vertex_columns[0].values);
}

TEST(MeshMerge, UnchangedSidesGiveTheOtherSide) {
  Mesh base = load_mesh("meshes/c3d_beetle.obj");
  Spots s = spots(base);
  Mesh ours = poke(base, s.a, s.r);
  MergeResult r = merge_meshes(base, ours, base);
  EXPECT_TRUE(r.clean());
  EXPECT_EQ(r.theirs_groups, 0u);
  EXPECT_TRUE(same_mesh(r.mesh, ours));
  EXPECT_TRUE(same_mesh(merge_meshes(base, base, ours).mesh, ours));
  EXPECT_TRUE(same_mesh(merge_meshes(base, base, base).mesh, base));
}

TEST(MeshMerge, IdenticalEditsDoNotConflict) {
  Mesh base = load_mesh("meshes/c3d_spot.obj");
  Spots s = spots(base);
  for (const Mesh& edit : {sculpt(base, s.a, s.r), delete_faces(base, s.a, s.r), poke(base, s.a, s.r)}) {
    MergeResult r = merge_meshes(base, edit, edit);
    EXPECT_TRUE(r.clean()) << r.conflicts.size() << " conflicts";
    EXPECT_GE(r.identical_regions, 1u);
    EXPECT_TRUE(same_mesh(r.mesh, edit));
    expect_well_formed(r.mesh);
  }
  // The same edit plus a different one elsewhere: both, once.
  Mesh ours = poke(base, s.a, s.r), theirs = delete_faces(poke(base, s.a, s.r), s.b, s.r);
  MergeResult r = merge_meshes(base, ours, theirs);
  EXPECT_TRUE(r.clean());
  EXPECT_TRUE(same_mesh(r.mesh, theirs));
}

TEST(MeshMerge, OverlappingEditsConflictAndTakeTheChosenSide) {
  Mesh base = load_mesh("meshes/c3d_spot.obj");
  Spots s = spots(base);
  struct Case {
    const char* name;
    Mesh ours, theirs;
  };
  std::vector<Case> cases;
  cases.push_back({"sculpt/delete", sculpt(base, s.a, s.r), delete_faces(base, s.near_a, s.r)});
  cases.push_back({"poke/sculpt", poke(base, s.a, s.r), sculpt(base, s.near_a, s.r)});
  cases.push_back({"delete/poke", delete_faces(base, s.a, s.r), poke(base, s.near_a, s.r)});
  cases.push_back({"sculpt/sculpt", sculpt(base, s.a, s.r), sculpt(base, s.near_a, s.r)});
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    MergeResult r = merge_meshes(base, c.ours, c.theirs);
    ASSERT_EQ(r.conflicts.size(), 1u);
    const MergeConflict& k = r.conflicts[0];
    EXPECT_EQ(k.number, 1u);
    EXPECT_EQ(k.taken, Side::Ours);
    EXPECT_GT(k.base_faces, 0u);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LE(k.box.lo[i], s.a[i] + 1e-9);
      EXPECT_GE(k.box.hi[i], s.a[i] - 1e-9);
    }
    // Nothing else changed, so taking ours gives ours and taking theirs gives theirs.
    EXPECT_TRUE(same_mesh(r.mesh, c.ours));
    expect_well_formed(r.mesh);
    MergeOptions take_theirs;
    take_theirs.conflict_choices = {Side::Theirs};
    MergeResult t = merge_meshes(base, c.ours, c.theirs, take_theirs);
    ASSERT_EQ(t.conflicts.size(), 1u);
    EXPECT_EQ(t.conflicts[0].taken, Side::Theirs);
    EXPECT_TRUE(same_mesh(t.mesh, c.theirs));
    expect_well_formed(t.mesh);
  }
  // A conflict next to a clean edit elsewhere: the clean one is applied either way.
  Mesh ours = sculpt(base, s.a, s.r), theirs = poke(delete_faces(base, s.near_a, s.r), s.b, s.r);
  MergeResult r = merge_meshes(base, ours, theirs);
  ASSERT_EQ(r.conflicts.size(), 1u);
  EXPECT_TRUE(same_mesh(r.mesh, poke(ours, s.b, s.r)));
}

// Cuts `m` into two islands by the plane x = centre: vertices on the cut get a twin at
// the same position for the faces on the +x side (as PLY/STL/glTF seams are stored).
Mesh with_seam(const Mesh& m) {
  double cx = 0;
  for (uint32_t v = 0; v < m.vertex_count(); ++v) cx += m.positions[3 * v];
  cx /= double(m.vertex_count());
  Mesh out = m;
  std::vector<uint8_t> below(m.vertex_count(), 0);
  for (uint32_t f = 0; f < m.face_count(); ++f)
    if (centroid(m, f)[0] < cx)
      for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) below[m.corner_vertices[k]] = 1;
  std::vector<uint32_t> twin(m.vertex_count(), kNone);
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    if (centroid(m, f)[0] < cx) continue;
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      uint32_t v = m.corner_vertices[k];
      if (!below[v]) continue;
      if (twin[v] == kNone) {
        twin[v] = uint32_t(out.vertex_count());
        out.positions.insert(out.positions.end(), m.positions.begin() + 3 * v, m.positions.begin() + 3 * v + 3);
      }
      out.corner_vertices[k] = twin[v];
    }
  }
  return out;
}

size_t shared_positions(const Mesh& m) {
  std::map<P, int> count;
  for (uint32_t v = 0; v < m.vertex_count(); ++v) ++count[pos(m, v)];
  size_t n = 0;
  for (auto& [p, c] : count) n += c > 1 ? c : 0;
  return n;
}

TEST(MeshMerge, SeamsStayDistinct) {
  Mesh base = with_seam(load_mesh("meshes/c3d_suzanne.obj"));
  size_t twins = shared_positions(base);
  ASSERT_GT(twins, 10u);
  // Edits on the seam itself: a sculpt moves both twins, a delete removes faces on both
  // sides of it; elsewhere the other side pokes.
  double cx = 0;
  for (uint32_t v = 0; v < base.vertex_count(); ++v) cx += base.positions[3 * v];
  cx /= double(base.vertex_count());
  P on_seam{};
  double best = 1e300;
  for (uint32_t v = 0; v < base.vertex_count(); ++v)
    if (double d = std::abs(base.positions[3 * v] - cx) + std::abs(base.positions[3 * v + 2]); d < best) best = d, on_seam = pos(base, v);
  double r = 0.1 * diagonal(base);
  P far = on_seam;
  double fd = 0;
  for (uint32_t v = 0; v < base.vertex_count(); ++v)
    if (double d = dist(pos(base, v), on_seam); d > fd) fd = d, far = pos(base, v);
  for (bool sculpting : {true, false}) {
    SCOPED_TRACE(sculpting ? "sculpt on the seam" : "delete on the seam");
    Mesh ours = sculpting ? sculpt(base, on_seam, r) : delete_faces(base, on_seam, r);
    Mesh theirs = poke(base, far, r);
    Mesh expected = poke(ours, far, r);
    MergeResult m = merge_meshes(base, ours, theirs);
    EXPECT_TRUE(m.clean());
    EXPECT_TRUE(same_mesh(m.mesh, expected));
    EXPECT_EQ(shared_positions(m.mesh), shared_positions(expected));
    expect_well_formed(m.mesh);
  }
}

TEST(MeshMerge, AttributesTravelWithTheirFaces) {
  // Spot has per-corner texcoords with UV seams: vertices of one position carry several.
  Mesh base = load_mesh("meshes/c3d_spot.obj");
  ASSERT_FALSE(base.corner_texcoords.empty());
  Spots s = spots(base);
  Mesh ours = delete_faces(base, s.a, s.r);
  Mesh theirs = poke(base, s.b, s.r);  // new faces with new and old texcoords
  Mesh expected = poke(ours, s.b, s.r);
  MergeResult r = merge_meshes(base, ours, theirs);
  EXPECT_TRUE(r.clean());
  EXPECT_TRUE(same_mesh(r.mesh, expected)) << "face keys include each corner's texcoord value";
  expect_well_formed(r.mesh);
  EXPECT_EQ(r.mesh.corner_texcoords.size(), r.mesh.corner_count());

  // A face whose texcoords alone changed on one side is that side's edit.
  uint32_t far_face = 0;
  for (uint32_t f = 0; f < base.face_count(); ++f)
    if (dist(centroid(base, f), s.a) > dist(centroid(base, far_face), s.a)) far_face = f;
  Mesh retex = base;
  retex.texcoords.insert(retex.texcoords.end(), {0.25, 0.75});
  retex.corner_texcoords[base.face_offsets[far_face]] = uint32_t(retex.texcoord_count() - 1);
  MergeResult t = merge_meshes(base, ours, retex);
  EXPECT_TRUE(t.clean());
  FaceKey want = face_key(retex, far_face);
  size_t found = 0;
  for (uint32_t f = 0; f < t.mesh.face_count(); ++f) found += face_key(t.mesh, f) == want;
  EXPECT_EQ(found, 1u);
  EXPECT_EQ(t.mesh.face_count(), ours.face_count());
  expect_well_formed(t.mesh);

  // Groups and materials travel too.
  Mesh named = load_mesh("meshes/igl_cylinder.obj");
  ASSERT_FALSE(named.names.empty());
  Spots n = spots(named);
  Mesh nours = poke(named, n.a, n.r), ntheirs = delete_faces(named, n.b, n.r);
  MergeResult g = merge_meshes(named, nours, ntheirs);
  expect_well_formed(g.mesh);
  EXPECT_TRUE(same_mesh(g.mesh, delete_faces(nours, n.b, n.r)));
  EXPECT_EQ(g.mesh.names, named.names);
  EXPECT_EQ(g.mesh.face_materials.size(), g.mesh.face_count());
}

}  // namespace
}  // namespace mvcs::core::merge

namespace mvcs::core::merge {
namespace {

// Real histories of 3D-printed parts (OBJ and binary STL exports of one CAD model):
// merging any two later versions against an earlier one finishes with a valid mesh.
TEST(MeshMerge, RealPartHistoriesMergeToValidMeshes) {
  for (const char* part : {"prusa-i3_x-carriage", "mendel90_sturdy_x_carriage"})
    for (const char* ext : {"obj", "stl"})
      for (auto [b, o, t] : {std::array<int, 3>{1, 2, 3}, {3, 5, 4}, {2, 6, 9}}) {
        auto path = [&](int i) {
          char name[64];
          std::snprintf(name, sizeof name, "histories/%s/%04d.%s", part, i, ext);
          return std::string(name);
        };
        SCOPED_TRACE(path(b) + " " + path(o) + " " + path(t));
        Mesh base = load_mesh(path(b)), ours = load_mesh(path(o)), theirs = load_mesh(path(t));
        MergeResult r = merge_meshes(base, ours, theirs);
        expect_well_formed(r.mesh);
        EXPECT_EQ(r.mesh.format, base.format);
        for (const MergeConflict& c : r.conflicts) EXPECT_GT(c.base_faces + c.ours_faces + c.theirs_faces, 0u);
        // Taking theirs for every conflict is valid too.
        MergeOptions theirs_side;
        theirs_side.conflict_default = Side::Theirs;
        expect_well_formed(merge_meshes(base, ours, theirs, theirs_side).mesh);
      }
}

}  // namespace
}  // namespace mvcs::core::merge

namespace mvcs::core::merge {
namespace {

// `m` with `part` appended, moved by `dx` along x (positions and faces only).
Mesh with_part(Mesh m, const Mesh& part, double dx) {
  uint32_t base = uint32_t(m.vertex_count());
  for (uint32_t v = 0; v < part.vertex_count(); ++v)
    m.positions.insert(m.positions.end(), {part.positions[3 * v] + dx, part.positions[3 * v + 1], part.positions[3 * v + 2]});
  for (uint32_t f = 0; f < part.face_count(); ++f) {
    for (uint32_t k = part.face_offsets[f]; k < part.face_offsets[f + 1]; ++k) {
      m.corner_vertices.push_back(base + part.corner_vertices[k]);
      if (!m.corner_texcoords.empty()) m.corner_texcoords.push_back(kNone);
      if (!m.corner_normals.empty()) m.corner_normals.push_back(kNone);
    }
    m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
  }
  return m;
}

Mesh bare(const Mesh& m) {
  Mesh b;
  b.positions = m.positions;
  b.face_offsets = m.face_offsets;
  b.corner_vertices = m.corner_vertices;
  return b;
}

TEST(MeshMerge, PartsAddedApartFromBaseAreAddedOnce) {
  Mesh base = bare(load_mesh("meshes/c3d_beetle.obj"));
  Mesh part = bare(load_mesh("meshes/c3d_suzanne.obj"));
  Mesh both = with_part(base, part, 10);
  MergeResult same = merge_meshes(base, both, both);
  EXPECT_TRUE(same.clean());
  EXPECT_TRUE(same_mesh(same.mesh, both));
  expect_well_formed(same.mesh);
  // Different parts are both added.
  MergeResult two = merge_meshes(base, both, with_part(base, part, -10));
  EXPECT_TRUE(two.clean());
  EXPECT_TRUE(same_mesh(two.mesh, with_part(both, part, -10)));
  // From nothing: both sides made the same mesh.
  MergeResult from_empty = merge_meshes(Mesh{}, part, part);
  EXPECT_TRUE(from_empty.clean());
  EXPECT_TRUE(same_mesh(from_empty.mesh, part));
}

}  // namespace
}  // namespace mvcs::core::merge

namespace mvcs::core::merge {
namespace {

// A cone: a pole over a ring of n vertices, and a second ring below joined by quads,
// like the poles of the Utah teapot where every fan triangle reaches one vertex.
Mesh cone(uint32_t n) {
  Mesh m;
  m.positions = {0, 0, 1};
  for (int ring = 0; ring < 2; ++ring)
    for (uint32_t i = 0; i < n; ++i) {
      double a = 2 * M_PI * i / n;
      m.positions.insert(m.positions.end(), {std::cos(a), std::sin(a), -double(ring)});
    }
  for (uint32_t i = 0; i < n; ++i) {
    uint32_t a = 1 + i, b = 1 + (i + 1) % n;
    m.corner_vertices.insert(m.corner_vertices.end(), {0, a, b});
    m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
    m.corner_vertices.insert(m.corner_vertices.end(), {a, a + n, b + n, b});
    m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
  }
  return m;
}

TEST(MeshMerge, EditsMeetingOnlyAtAnUnchangedPoleMerge) {
  Mesh base = cone(32);
  P west{-1, 0, 0};
  // Ours deletes fan triangles in the east, theirs moves ring vertices in the west.
  Mesh ours = delete_faces(base, {1, 0, 0.5}, 0.6), theirs = sculpt(base, west, 0.5);
  ASSERT_LT(ours.face_count(), base.face_count());
  MergeResult r = merge_meshes(base, ours, theirs);
  EXPECT_TRUE(r.clean());
  EXPECT_TRUE(same_mesh(r.mesh, delete_faces(sculpt(base, west, 0.5), {1, 0, 0.5}, 0.6)));
  expect_well_formed(r.mesh);
  // Moving the pole itself is an overlap with every fan edit.
  Mesh lifted = base;
  lifted.positions[2] = 1.5;
  MergeResult c = merge_meshes(base, ours, lifted);
  EXPECT_EQ(c.conflicts.size(), 1u);
}

// ---- Labels for the three-way picture (MergeResult::labels) ----

size_t count_bits(const std::vector<uint8_t>& labels, uint8_t bit) {
  return size_t(std::count_if(labels.begin(), labels.end(), [&](uint8_t b) { return (b & bit) != 0; }));
}
size_t count_moved(const std::vector<VertexMove>& moves, double VertexMove::*side) {
  return size_t(std::count_if(moves.begin(), moves.end(), [&](const VertexMove& m) { return m.*side != 0; }));
}
size_t count_origin(const MergeResult& r, FaceOrigin o) {
  return size_t(std::count(r.labels.merged_origins.begin(), r.labels.merged_origins.end(), o));
}

// Sizes, and each side's face identity: its faces are its added ones plus partners of
// the base faces it kept.
void expect_consistent_labels(const Mesh& base, const Mesh& ours, const Mesh& theirs, const MergeResult& r) {
  const MergeLabels& l = r.labels;
  ASSERT_EQ(l.base_faces.size(), base.face_count());
  ASSERT_EQ(l.ours_faces.size(), ours.face_count());
  ASSERT_EQ(l.theirs_faces.size(), theirs.face_count());
  ASSERT_EQ(l.merged_faces.size(), r.mesh.face_count());
  ASSERT_EQ(l.merged_origins.size(), r.mesh.face_count());
  ASSERT_EQ(l.base_vertices.size(), base.vertex_count());
  ASSERT_EQ(l.ours_vertices.size(), ours.vertex_count());
  ASSERT_EQ(l.theirs_vertices.size(), theirs.vertex_count());
  ASSERT_EQ(l.merged_vertices.size(), r.mesh.vertex_count());
  EXPECT_EQ(ours.face_count() - count_bits(l.ours_faces, kFaceEditedByOurs),
            base.face_count() - count_bits(l.base_faces, kFaceEditedByOurs));
  EXPECT_EQ(theirs.face_count() - count_bits(l.theirs_faces, kFaceEditedByTheirs),
            base.face_count() - count_bits(l.base_faces, kFaceEditedByTheirs));
  // A side's own mesh carries only its own bits and moves.
  EXPECT_EQ(count_bits(l.ours_faces, kFaceEditedByTheirs | kFaceMovedByTheirs), 0u);
  EXPECT_EQ(count_bits(l.theirs_faces, kFaceEditedByOurs | kFaceMovedByOurs), 0u);
  EXPECT_EQ(count_moved(l.ours_vertices, &VertexMove::theirs), 0u);
  EXPECT_EQ(count_moved(l.theirs_vertices, &VertexMove::ours), 0u);
  EXPECT_EQ(count_moved(l.ours_vertices, &VertexMove::ours), count_moved(l.base_vertices, &VertexMove::ours));
  EXPECT_EQ(count_moved(l.theirs_vertices, &VertexMove::theirs), count_moved(l.base_vertices, &VertexMove::theirs));
  // No groups on a side, no labels of it.
  if (r.ours_groups == 0) {
    EXPECT_EQ(count_bits(l.base_faces, kFaceEditedByOurs | kFaceMovedByOurs) + count_moved(l.base_vertices, &VertexMove::ours), 0u);
  }
  if (r.theirs_groups == 0) {
    EXPECT_EQ(count_bits(l.base_faces, kFaceEditedByTheirs | kFaceMovedByTheirs) +
                  count_moved(l.base_vertices, &VertexMove::theirs), 0u);
  }
  // Conflict faces are the faces the conflicts count; merged conflict faces are the taken side's.
  size_t base_in = 0, ours_in = 0, theirs_in = 0, merged_in = 0;
  for (const MergeConflict& c : r.conflicts) {
    base_in += c.base_faces;
    ours_in += c.ours_faces;
    theirs_in += c.theirs_faces;
    merged_in += c.taken == Side::Ours ? c.ours_faces : c.theirs_faces;
  }
  EXPECT_EQ(count_bits(l.base_faces, kFaceInConflict), base_in);
  EXPECT_EQ(count_bits(l.ours_faces, kFaceInConflict), ours_in);
  EXPECT_EQ(count_bits(l.theirs_faces, kFaceInConflict), theirs_in);
  EXPECT_EQ(count_bits(l.merged_faces, kFaceInConflict), merged_in);
  EXPECT_EQ(count_origin(r, FaceOrigin::ConflictOurs) + count_origin(r, FaceOrigin::ConflictTheirs), merged_in);
  for (size_t f = 0; f < l.merged_faces.size(); ++f) {
    bool in = (l.merged_faces[f] & kFaceInConflict) != 0;
    bool conflict_origin = l.merged_origins[f] == FaceOrigin::ConflictOurs || l.merged_origins[f] == FaceOrigin::ConflictTheirs;
    EXPECT_EQ(in, conflict_origin) << "merged face " << f;
  }
}

TEST(MeshMergeLabels, ApartEditsAreLabelledBySide) {
  Mesh base = load_mesh("meshes/c3d_spot.obj");
  Spots s = spots(base);
  Mesh poked = poke(base, s.a, s.r), deleted = delete_faces(base, s.b, s.r), sculpted = sculpt(base, s.b, s.r);
  {
    MergeResult r = merge_meshes(base, poked, deleted);
    ASSERT_TRUE(r.clean());
    expect_consistent_labels(base, poked, deleted, r);
    const MergeLabels& l = r.labels;
    size_t poked_faces = count_bits(l.base_faces, kFaceEditedByOurs);
    EXPECT_GT(poked_faces, 0u);
    EXPECT_EQ(count_bits(l.ours_faces, kFaceEditedByOurs), poked.face_count() - base.face_count() + poked_faces);
    EXPECT_EQ(count_bits(l.base_faces, kFaceEditedByTheirs), base.face_count() - deleted.face_count());
    EXPECT_EQ(count_bits(l.theirs_faces, kFaceEditedByTheirs), 0u);  // a deletion adds nothing
    EXPECT_EQ(count_bits(l.base_faces, kFaceMovedByOurs | kFaceMovedByTheirs), 0u);  // nothing moved
    EXPECT_EQ(count_bits(l.base_faces, kFaceInConflict), 0u);
    // The merged mesh: ours' added faces, base's other faces, theirs' deletion.
    EXPECT_EQ(count_bits(l.merged_faces, kFaceEditedByOurs), count_bits(l.ours_faces, kFaceEditedByOurs));
    EXPECT_EQ(count_origin(r, FaceOrigin::Ours), count_bits(l.ours_faces, kFaceEditedByOurs));
    EXPECT_EQ(count_origin(r, FaceOrigin::Base), r.mesh.face_count() - count_origin(r, FaceOrigin::Ours));
    EXPECT_EQ(count_origin(r, FaceOrigin::Theirs), 0u);
  }
  {
    MergeResult r = merge_meshes(base, poked, sculpted);
    ASSERT_TRUE(r.clean());
    expect_consistent_labels(base, poked, sculpted, r);
    const MergeLabels& l = r.labels;
    size_t moved = count_moved(l.base_vertices, &VertexMove::theirs);
    size_t expected_moved = 0;
    double largest = 0;
    for (uint32_t v = 0; v < base.vertex_count(); ++v)
      if (double d = dist(pos(base, v), pos(sculpted, v)); d > 0) ++expected_moved, largest = std::max(largest, d);
    EXPECT_EQ(moved, expected_moved);
    double labelled_largest = 0;
    for (const VertexMove& m : l.base_vertices) labelled_largest = std::max(labelled_largest, m.theirs);
    EXPECT_NEAR(labelled_largest, largest, 1e-12);
    EXPECT_EQ(count_bits(l.base_faces, kFaceEditedByTheirs), 0u);  // moves keep faces
    EXPECT_GT(count_bits(l.base_faces, kFaceMovedByTheirs), 0u);
    EXPECT_GT(count_bits(l.theirs_faces, kFaceMovedByTheirs), 0u);
    // Applied: the merged mesh has theirs' moves and faces moved by theirs.
    EXPECT_EQ(count_moved(l.merged_vertices, &VertexMove::theirs), moved);
    EXPECT_EQ(count_bits(l.merged_faces, kFaceMovedByTheirs), count_bits(l.base_faces, kFaceMovedByTheirs));
    EXPECT_EQ(count_origin(r, FaceOrigin::Theirs), count_bits(l.base_faces, kFaceMovedByTheirs));
  }
  // One side unchanged: no labels of it.
  MergeResult r = merge_meshes(base, poked, base);
  expect_consistent_labels(base, poked, base, r);
  EXPECT_EQ(count_bits(r.labels.theirs_faces, 0xFF), 0u);
}

TEST(MeshMergeLabels, ConflictFacesAreTheConflictsFaces) {
  Mesh base = load_mesh("meshes/c3d_spot.obj");
  Spots s = spots(base);
  std::vector<std::pair<Mesh, Mesh>> cases;
  cases.push_back({sculpt(base, s.a, s.r), delete_faces(base, s.near_a, s.r)});
  cases.push_back({poke(base, s.a, s.r), sculpt(base, s.near_a, s.r)});
  cases.push_back({delete_faces(base, s.a, s.r), poke(base, s.near_a, s.r)});
  for (const auto& [ours, theirs] : cases) {
    for (Side side : {Side::Ours, Side::Theirs}) {
      MergeOptions o;
      o.conflict_default = side;
      MergeResult r = merge_meshes(base, ours, theirs, o);
      ASSERT_EQ(r.conflicts.size(), 1u);
      expect_consistent_labels(base, ours, theirs, r);
      EXPECT_GT(count_bits(r.labels.base_faces, kFaceInConflict), 0u);
      EXPECT_EQ(count_origin(r, side == Side::Ours ? FaceOrigin::ConflictTheirs : FaceOrigin::ConflictOurs), 0u);
      // Nothing else changed: every edit of the taken side is in the conflict.
      EXPECT_EQ(count_origin(r, FaceOrigin::Ours) + count_origin(r, FaceOrigin::Theirs), 0u);
    }
  }
}

TEST(MeshMergeLabels, IdenticalEditsAreBothSidesAndNoConflict) {
  Mesh base = load_mesh("meshes/c3d_spot.obj");
  Spots s = spots(base);
  Mesh edit = poke(base, s.a, s.r);
  MergeResult r = merge_meshes(base, edit, edit);
  ASSERT_TRUE(r.clean());
  expect_consistent_labels(base, edit, edit, r);
  const MergeLabels& l = r.labels;
  EXPECT_GT(count_bits(l.base_faces, kFaceEditedByOurs), 0u);
  EXPECT_EQ(count_bits(l.base_faces, kFaceEditedByOurs), count_bits(l.base_faces, kFaceEditedByTheirs));
  EXPECT_EQ(count_bits(l.base_faces, kFaceInConflict), 0u);
  EXPECT_EQ(count_origin(r, FaceOrigin::Ours), count_bits(l.ours_faces, kFaceEditedByOurs));  // applied once, as ours
  EXPECT_EQ(count_origin(r, FaceOrigin::Theirs), 0u);
}

}  // namespace
}  // namespace mvcs::core::merge
