// Alignment before matching: a derivative that is the original (or a part of it) under a
// turn, scale, mirror or move is matched in the aligned frame, and the transform is found.
#include "core/matching/Alignment.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "core/matching/MeshDiff.h"
#include "tests/SharedData.h"
#include "tests/core/matching/ShuffledMesh.h"

namespace mvcs::core::matching {
namespace {

using geometry::Similarity;
using test::bare;
using test::load_mesh;
using test::shuffle;
using test::Shuffled;

Similarity turn(double degrees, Vec3 axis, double scale, Vec3 t) {
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  const double n = geometry::norm(axis);
  const double x = axis[0] / n, y = axis[1] / n, z = axis[2] / n;
  Similarity m;
  m.rotation = {{{c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s},
                 {y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s},
                 {z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c)}}};
  m.scale = scale;
  m.translation = t;
  return m;
}

// `m` with the vertices for which `moves(v)` holds carried by s.
template <class Moves>
Mesh transformed(const Mesh& m, const Similarity& s, Moves moves) {
  Mesh out = m;
  for (uint32_t v = 0; v < m.vertex_count(); ++v) {
    if (!moves(v)) continue;
    Vec3 p = s.apply(geometry::position(m, v));
    for (int k = 0; k < 3; ++k) out.positions[3 * v + k] = p[k];
  }
  return out;
}

// Every vertex of b matched to where it came from, and nothing added or deleted.
void expect_exact_correspondence(const MeshDiff& d, const Shuffled& b) {
  EXPECT_TRUE(d.faces_added.empty());
  EXPECT_TRUE(d.faces_deleted.empty());
  ASSERT_EQ(d.vertex_matches.size(), b.vertex_origin.size());
  size_t right = 0;
  for (auto [u, w] : d.vertex_matches) right += b.vertex_origin[w] == u;
  EXPECT_EQ(right, b.vertex_origin.size());
}

TEST(Alignment, WholeMeshTurnsScalesAndMirrorsAreFoundAndMatchedExactly) {
  const Mesh a = bare(load_mesh("meshes/c3d_spot.obj"));
  Similarity mirror;
  mirror.rotation = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  const Similarity cases[] = {
      turn(0, {1, 0, 0}, 0.01, {3, 1, 2}),        // cm -> m, and a move
      turn(90, {1, 0, 0}, 1, {0, 0, 0}),          // Y-up -> Z-up
      mirror,                                     // a handedness flip, winding kept
      turn(37, {1, 2, 3}, 1.13, {0.5, -2, 1}),    // any turn, any scale
  };
  for (const Similarity& s : cases) {
    Shuffled b = shuffle(transformed(a, s, [](uint32_t) { return true; }), 5);
    MeshDiff d = diff_meshes(a, b.mesh);
    ASSERT_EQ(d.alignment.transforms.size(), 1u);
    EXPECT_TRUE(d.alignment.whole);
    EXPECT_TRUE(d.no_edits()) << "a move within round-off of the aligned position is no move";
    EXPECT_FALSE(d.unchanged()) << "the transform itself is a change";
    expect_exact_correspondence(d, b);
    const Similarity& found = d.alignment.transforms[0].transform;
    EXPECT_NEAR(found.scale, s.scale, 1e-12 * s.scale);
    EXPECT_EQ(found.mirrored(), s.mirrored());
    for (uint32_t v = 0; v < a.vertex_count(); v += 97)
      EXPECT_LT(geometry::distance(found.apply(geometry::position(a, v)), s.apply(geometry::position(a, v))), 1e-9);
  }
}

TEST(Alignment, AnEditUnderATransformIsReportedInTheAlignedFrame) {
  const Mesh a = bare(load_mesh("meshes/c3d_spot.obj"));
  const Similarity s = turn(90, {1, 0, 0}, 0.01, {0, 0, 0});
  // Lift one vertex by a tenth of the bounding box, then turn and scale everything.
  Mesh edited = a;
  edited.positions[3 * 100 + 1] += 0.1;
  Shuffled b = shuffle(transformed(edited, s, [](uint32_t) { return true; }), 2);
  MeshDiff d = diff_meshes(a, b.mesh);
  ASSERT_TRUE(d.alignment.whole);
  ASSERT_EQ(d.vertices_moved.size(), 1u);
  EXPECT_EQ(d.vertices_moved[0].a, 100u);
  EXPECT_NEAR(d.vertices_moved[0].distance, 0.1 * 0.01, 1e-12) << "in b's units";
  expect_exact_correspondence(d, b);
}

TEST(Alignment, APartMovedOnItsOwnHasItsOwnTransform) {
  // The beetle has two parts; its 6-vertex part is turned and moved, the body stays.
  const Mesh a = bare(load_mesh("meshes/c3d_beetle.obj"));
  auto graph = distance::build_mesh_graph(a);
  // The small part: vertices reachable from a face of it (the body has 1142 vertices).
  std::vector<uint8_t> small(a.vertex_count(), 0);
  {
    std::vector<uint32_t> seen(a.vertex_count(), UINT32_MAX), stack;
    uint32_t id = 0;
    for (uint32_t v = 0; v < a.vertex_count(); ++v) {
      if (seen[v] != UINT32_MAX) continue;
      std::vector<uint32_t> members;
      seen[v] = id;
      stack.push_back(v);
      while (!stack.empty()) {
        uint32_t x = stack.back();
        stack.pop_back();
        members.push_back(x);
        for (uint32_t y : graph.neighbors_of_vertex(x))
          if (seen[y] == UINT32_MAX) seen[y] = id, stack.push_back(y);
      }
      if (members.size() < 100)
        for (uint32_t x : members) small[x] = 1;
      ++id;
    }
  }
  const Similarity s = turn(60, {0, 1, 1}, 1, {0.3, 0, 0});
  Shuffled b = shuffle(transformed(a, s, [&](uint32_t v) { return small[v] != 0; }), 9);
  MeshDiff d = diff_meshes(a, b.mesh);
  ASSERT_EQ(d.alignment.transforms.size(), 1u);
  EXPECT_FALSE(d.alignment.whole);
  EXPECT_EQ(d.alignment.transforms[0].parts, 1u);
  EXPECT_EQ(d.alignment.transforms[0].vertices, 6u);
  EXPECT_TRUE(d.no_edits());
  expect_exact_correspondence(d, b);
}

TEST(Alignment, NothingIsLookedForWhereNothingMovedAndNoneIsFoundInASculpt) {
  const Mesh a = bare(load_mesh("meshes/c3d_spot.obj"));
  auto ga = distance::build_mesh_graph(a);
  EXPECT_TRUE(find_alignment(ga, ga).empty());
  // A sculpt: every vertex pushed along x by a smooth, non-rigid amount.
  Mesh sculpted = a;
  for (uint32_t v = 0; v < a.vertex_count(); ++v) sculpted.positions[3 * v] += 0.05 * std::sin(5 * a.positions[3 * v + 1]);
  auto gs = distance::build_mesh_graph(sculpted);
  EXPECT_TRUE(find_alignment(ga, gs).empty());
  AlignOptions off;
  off.enabled = false;
  const Mesh turned = transformed(a, turn(90, {1, 0, 0}, 1, {0, 0, 0}), [](uint32_t) { return true; });
  auto gt = distance::build_mesh_graph(turned);
  EXPECT_TRUE(find_alignment(ga, gt, off).empty());
  EXPECT_FALSE(find_alignment(ga, gt).empty());
}

TEST(Alignment, AMirroredSymmetricMeshIsAMirrorNotAnInsideOutCopy) {
  // igl_cube.off is symmetric in x: its mirror image has every vertex at a position of a,
  // but each face's corners run the other way round.
  const Mesh a = bare(load_mesh("meshes/igl_cube.off"));
  Similarity mirror;
  mirror.rotation = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Shuffled b = shuffle(transformed(a, mirror, [](uint32_t) { return true; }), 4);
  MeshDiff d = diff_meshes(a, b.mesh);
  ASSERT_TRUE(d.alignment.whole);
  EXPECT_TRUE(d.alignment.transforms[0].transform.mirrored());
  EXPECT_TRUE(d.no_edits());
  EXPECT_EQ(geometry::read_similarity(d.alignment.transforms[0].transform).mirror_axis, 0)
      << "of the cube's symmetries, the plain mirror in x reads as what was done";
}

// n x n quads on each side of the unit cube at `at`: a part every one of whose 48
// symmetries keeps its connectivity, so colours single out none of its vertices.
void add_grid_cube(Mesh& m, int n, Vec3 at) {
  std::map<std::array<int, 3>, uint32_t> index;
  auto vertex = [&](std::array<int, 3> g) {
    auto [it, fresh] = index.try_emplace(g, static_cast<uint32_t>(m.vertex_count()));
    if (fresh)
      for (int k = 0; k < 3; ++k) m.positions.push_back(at[k] + static_cast<double>(g[k]) / n);
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side <= n; side += n)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          const int u = (axis + 1) % 3, w = (axis + 2) % 3;
          std::array<std::array<int, 2>, 4> quad{{{i, j}, {i + 1, j}, {i + 1, j + 1}, {i, j + 1}}};
          if (side == 0) std::swap(quad[1], quad[3]);  // outward on both sides
          for (auto [x, y] : quad) {
            std::array<int, 3> g{};
            g[axis] = side, g[u] = x, g[w] = y;
            m.corner_vertices.push_back(vertex(g));
          }
          m.face_offsets.push_back(static_cast<uint32_t>(m.corner_vertices.size()));
        }
}

TEST(Alignment, IdenticalCopiesMovedFartherThanTheirSpacingEachFindAnImage) {
  // Twelve identical symmetric parts in a row (teeth, bolts), each turned and moved by
  // more than the spacing: each is carried onto one copy in b, none is rebuilt.
  Mesh a;
  for (int c = 0; c < 12; ++c) add_grid_cube(a, 4, {1.5 * c, 0, 0});
  const uint32_t per = a.vertex_count() / 12;
  Mesh moved = a;
  for (uint32_t c = 0; c < 12; ++c) {
    const Vec3 centre{1.5 * c + 0.5, 0.5, 0.5};
    const Similarity spin = turn(15.0 + 6 * c, {1.0 + c % 3, 1, 2.0 - c % 2}, 1, {0, 0, 0});
    const Vec3 shift{2.0 * std::cos(c), 1.0 * std::sin(2.0 * c), 0.5};
    for (uint32_t v = c * per; v < (c + 1) * per; ++v) {
      Vec3 p = geometry::position(a, v);
      for (int k = 0; k < 3; ++k) p[k] -= centre[k];
      p = spin.apply(p);
      for (int k = 0; k < 3; ++k) moved.positions[3 * v + k] = p[k] + centre[k] + shift[k];
    }
  }
  Shuffled b = shuffle(moved, 4);
  MeshDiff d = diff_meshes(a, b.mesh);
  EXPECT_FALSE(d.alignment.whole);
  EXPECT_EQ(d.alignment.transforms.size(), 12u);
  EXPECT_TRUE(d.faces_added.empty());
  EXPECT_TRUE(d.faces_deleted.empty());
  EXPECT_TRUE(d.no_edits()) << "each copy lands on a copy in b within round-off";
  EXPECT_EQ(d.vertex_matches.size(), a.vertex_count());
}

TEST(Alignment, SelfSymmetricPartsMovedTogetherShareOneTransform) {
  // Two boxes mirrored as a whole: each box alone fits any of its 48 symmetries, but one
  // mirror carries both, and that is what is reported.
  Mesh a;
  add_grid_cube(a, 1, {0, 0, 0});
  add_grid_cube(a, 1, {0.5, 2, 0.25});
  Similarity mirror;
  mirror.rotation = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  Shuffled b = shuffle(transformed(a, mirror, [](uint32_t) { return true; }), 3);
  MeshDiff d = diff_meshes(a, b.mesh);
  EXPECT_TRUE(d.alignment.whole);
  ASSERT_EQ(d.alignment.transforms.size(), 1u);
  EXPECT_TRUE(d.alignment.transforms[0].transform.mirrored());
  EXPECT_TRUE(d.no_edits());
}

TEST(Alignment, SymmetricPartsSculptedEverywhereAreMatchedThroughTheirLeastMovedImage) {
  // A symmetric part (and twelve identical copies of it) deformed everywhere: no
  // bit-identical anchor, no rigid transform, and colours that name no face alone. Of the
  // part's symmetric images, the one that moves it least is its own.
  for (int copies : {1, 12}) {
    SCOPED_TRACE(copies);
    Mesh a;
    for (int c = 0; c < copies; ++c) add_grid_cube(a, 4, {3.0 * c, 0, 0});
    Mesh sculpted = a;
    for (uint32_t v = 0; v < a.vertex_count(); ++v) {
      const double cx = 3.0 * std::floor(a.positions[3 * v] / 3.0) + 0.5;
      const Vec3 p = geometry::position(a, v), d{p[0] - cx, p[1] - 0.5, p[2] - 0.5};
      const double swell = 1 + 0.4 * d[2] + 0.2 * d[0] * d[1];
      for (int k = 0; k < 3; ++k) sculpted.positions[3 * v + k] = (k == 0 ? cx : 0.5) + swell * d[k] + 0.3;
    }
    Shuffled b = shuffle(sculpted, 8);
    MeshDiff d = diff_meshes(a, b.mesh);
    EXPECT_TRUE(d.alignment.empty());
    expect_exact_correspondence(d, b);
  }
}

TEST(Alignment, TopologySeedsMatchAPartThatMovedAndBentEverywhere) {
  // Every vertex moved by a bend (no bit-identical anchor, no rigid transform): the
  // colours of the unchanged connectivity carry the match.
  const Mesh a = bare(load_mesh("meshes/c3d_fandisk.obj"));
  Mesh bent = a;
  for (uint32_t v = 0; v < a.vertex_count(); ++v) {
    double x = a.positions[3 * v], y = a.positions[3 * v + 1];
    double angle = 0.8 * x;
    bent.positions[3 * v] = (y + 2) * std::sin(angle);
    bent.positions[3 * v + 1] = (y + 2) * std::cos(angle) - 2;
  }
  Shuffled b = shuffle(bent, 6);
  MeshDiff d = diff_meshes(a, b.mesh);
  EXPECT_TRUE(d.alignment.empty());
  expect_exact_correspondence(d, b);
}

}  // namespace
}  // namespace mvcs::core::matching
