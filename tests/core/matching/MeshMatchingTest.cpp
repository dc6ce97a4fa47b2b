// The matching core on plain arrays: what a diff must report for edits whose answer is
// known exactly, on shared meshes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "core/matching/MeshDiff.h"
#include "core/geometry/MeshBuilder.h"
#include "core/matching/MeshMatching.h"
#include "tests/SharedData.h"
#include "tests/core/matching/ShuffledMesh.h"

namespace mvcs::core::matching {
namespace {

using test::load_mesh;
using test::shared_data;
using test::bare;
using test::shuffle;
using test::Shuffled;

double vertex_accuracy(const Matching& m, const std::vector<int32_t>& truth_b_to_a) {
  size_t ok = 0;
  for (size_t b = 0; b < truth_b_to_a.size(); ++b) ok += m.vertex_b_to_a[b] == truth_b_to_a[b];
  return double(ok) / double(truth_b_to_a.size());
}

TEST(MeshMatching, ShuffleOfEveryKindOfMeshIsNoChange) {
  for (const char* name : {"meshes/c3d_suzanne.obj", "meshes/c3d_beetle.obj", "meshes/igl_cube_40k.obj",
                           "meshes/c3d_beast.obj", "meshes/igl_inspired_mesh_quads_Conjugate.off"}) {
    SCOPED_TRACE(name);
    Mesh a = bare(load_mesh(shared_data() / name));
    Shuffled b = shuffle(a, 7);
    MeshDiff d = diff_meshes(a, b.mesh);
    EXPECT_TRUE(d.unchanged());
    EXPECT_EQ(d.face_matches.size(), a.face_count());
    EXPECT_EQ(d.regions, 0u);
    for (auto [fa, fb] : d.face_matches) EXPECT_EQ(b.face_origin[fb], fa);
  }
}

TEST(MeshMatching, TwinVerticesAtOnePositionKeepTheirOwnFaces) {
  // Two triangles sharing an edge position but not its vertices (a seam).
  Mesh a;
  a.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  a.corner_vertices = {0, 1, 2, 3, 5, 4};
  a.face_offsets = {0, 3, 6};
  Shuffled b = shuffle(a, 3);
  MeshDiff d = diff_meshes(a, b.mesh);
  EXPECT_TRUE(d.unchanged());
  for (auto [va, vb] : d.vertex_matches) EXPECT_EQ(b.vertex_origin[vb], va);
}

TEST(MeshMatching, OneMovedVertexIsAMoveNotNewFaces) {
  Mesh a = bare(load_mesh(shared_data() / "meshes/c3d_spot.obj"));
  Mesh b = a;
  b.positions[3 * 100 + 1] += 0.05;
  MeshDiff d = diff_meshes(a, b);
  ASSERT_EQ(d.vertices_moved.size(), 1u);
  EXPECT_EQ(d.vertices_moved[0].a, 100u);
  EXPECT_EQ(d.vertices_moved[0].b, 100u);
  EXPECT_NEAR(d.vertices_moved[0].distance, 0.05, 1e-12);
  EXPECT_TRUE(d.faces_added.empty());
  EXPECT_TRUE(d.faces_deleted.empty());
  EXPECT_EQ(d.regions, 1u);
}

TEST(MeshMatching, DeletedFacesAndTheirVerticesAreExactlyTheDeletedOnes) {
  Mesh a = bare(load_mesh(shared_data() / "meshes/c3d_suzanne.obj"));
  // Drop the faces whose first corner is below some height, and the vertices nothing uses.
  std::vector<uint8_t> gone(a.face_count());
  for (uint32_t f = 0; f < a.face_count(); ++f) gone[f] = a.positions[3 * a.corner_vertices[a.face_offsets[f]] + 1] < -0.3;
  geometry::MeshBuilder kept(a);
  for (uint32_t f = 0; f < a.face_count(); ++f)
    if (gone[f]) kept.remove_face(f);
  Mesh b = kept.finish(geometry::MeshBuilder::Compaction::FirstUse);
  MeshDiff d = diff_meshes(a, b);
  std::vector<uint32_t> expected_deleted;
  for (uint32_t f = 0; f < a.face_count(); ++f)
    if (gone[f]) expected_deleted.push_back(f);
  EXPECT_EQ(d.faces_deleted, expected_deleted);
  EXPECT_TRUE(d.faces_added.empty());
  EXPECT_TRUE(d.vertices_moved.empty());
  EXPECT_TRUE(d.vertices_added.empty());
  size_t unused = 0;
  for (uint32_t v = 0; v < a.vertex_count(); ++v) unused += kept.result_vertex(v) == kNone;
  EXPECT_EQ(d.vertices_deleted.size(), unused);
}

TEST(MeshMatching, SculptFarBeyondTheGeometricTermIsCarriedByAdjacency) {
  // A bump of 25 average edges over a radius of 25: the position term saturates,
  // connectivity is unchanged, and the rest of the cow stays where it was.
  Mesh a = bare(load_mesh(shared_data() / "meshes/c3d_spot.obj"));
  MeshGraph g = build_mesh_graph(a);
  double edge = g.edge_length_sum / double(g.edge_count);
  Mesh moved = a;
  Vec3 c = g.position(0);
  double radius = 25 * edge;
  for (uint32_t v = 0; v < a.vertex_count(); ++v) {
    Vec3 p = g.position(v);
    double d = std::sqrt((p[0] - c[0]) * (p[0] - c[0]) + (p[1] - c[1]) * (p[1] - c[1]) + (p[2] - c[2]) * (p[2] - c[2]));
    double w = std::pow(std::max(0.0, 1 - (d / radius) * (d / radius)), 2);
    for (int k = 0; k < 3; ++k) moved.positions[3 * v + k] += 25 * edge * w * g.vertex_normals[v][k];
  }
  Shuffled b = shuffle(moved, 11);
  Matching m = match_meshes(a, b.mesh);
  std::vector<int32_t> truth(b.vertex_origin.begin(), b.vertex_origin.end());
  EXPECT_GE(vertex_accuracy(m, truth), 0.99);
  MeshDiff d = describe_matching(g, build_mesh_graph(b.mesh), m);
  EXPECT_LE(d.faces_added.size(), a.face_count() / 100);
}

TEST(MeshMatching, ADeleteHereAndAPokeThereAreTwoRegionsWithNothingMoved) {
  Mesh a = bare(load_mesh(shared_data() / "meshes/c3d_spot.obj"));
  MeshGraph g = build_mesh_graph(a);
  // Delete the faces near vertex 0, poke (split at its centre) the face farthest from it.
  Vec3 c = g.position(0);
  auto dist = [&](const Vec3& p) { return std::hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]); };
  uint32_t far = 0;
  for (uint32_t f = 0; f < a.face_count(); ++f)
    if (dist(g.face_centroids[f]) > dist(g.face_centroids[far])) far = f;
  Mesh b;
  b.positions = a.positions;
  for (uint32_t f = 0; f < a.face_count(); ++f) {
    auto corners = g.corners(f);
    if (dist(g.face_centroids[f]) < 0.15) continue;
    if (f == far) {
      uint32_t centre = static_cast<uint32_t>(b.vertex_count());
      for (int k = 0; k < 3; ++k) b.positions.push_back(g.face_centroids[f][k]);
      for (size_t k = 0; k < corners.size(); ++k) {
        for (uint32_t v : {corners[k], corners[(k + 1) % corners.size()], centre}) b.corner_vertices.push_back(v);
        b.face_offsets.push_back(static_cast<uint32_t>(b.corner_vertices.size()));
      }
      continue;
    }
    b.corner_vertices.insert(b.corner_vertices.end(), corners.begin(), corners.end());
    b.face_offsets.push_back(static_cast<uint32_t>(b.corner_vertices.size()));
  }
  MeshDiff d = diff_meshes(a, b);
  EXPECT_TRUE(d.vertices_moved.empty());
  EXPECT_EQ(d.regions, 2u);
  EXPECT_EQ(d.vertices_added.size(), 1u);
}

TEST(MeshMatching, ReversedFaceChangedItsAdjacency) {
  Mesh a = bare(load_mesh(shared_data() / "meshes/c3d_suzanne.obj"));
  Mesh b = a;
  std::reverse(b.corner_vertices.begin() + b.face_offsets[5], b.corner_vertices.begin() + b.face_offsets[6]);
  MeshDiff d = diff_meshes(a, b);
  EXPECT_EQ(d.faces_deleted, std::vector<uint32_t>{5});
  EXPECT_EQ(d.faces_added, std::vector<uint32_t>{5});
  EXPECT_TRUE(d.vertices_moved.empty());
}

TEST(MeshMatching, NewUvsAloneAreAChange) {
  Mesh a = load_mesh(shared_data() / "meshes/c3d_spot.obj");
  ASSERT_FALSE(a.corner_texcoords.empty());
  Mesh b = a;
  uint32_t t = b.corner_texcoords[b.face_offsets[3]];
  b.texcoords.push_back(b.texcoords[t * b.texcoord_dim] + 0.25);
  for (size_t k = 1; k < b.texcoord_dim; ++k) b.texcoords.push_back(b.texcoords[t * b.texcoord_dim + k]);
  b.corner_texcoords[b.face_offsets[3]] = static_cast<uint32_t>(b.texcoord_count() - 1);
  MeshDiff d = diff_meshes(a, b);
  ASSERT_EQ(d.faces_attributes_changed.size(), 1u);
  EXPECT_EQ(d.faces_attributes_changed[0], (std::pair<uint32_t, uint32_t>{3, 3}));
  EXPECT_FALSE(d.unchanged());
  EXPECT_TRUE(d.faces_added.empty());
}

TEST(MeshMatching, IdenticalMeshesCostNothing) {
  Mesh a = bare(load_mesh(shared_data() / "meshes/c3d_suzanne.obj"));
  Matching m = match_meshes(a, shuffle(a, 5).mesh);
  EXPECT_EQ(m.cost.unmatched, 0);
  EXPECT_NEAR(m.cost.geometric, 0, 1e-9);
  EXPECT_NEAR(m.cost.adjacency, 0, 1e-9);
  Mesh empty;
  Matching none = match_meshes(a, empty);
  EXPECT_EQ(none.cost.unmatched, double(a.vertex_count() + a.face_count()));
}

TEST(MeshMatching, ResultDoesNotDependOnThreads) {
  Mesh a = bare(load_mesh(shared_data() / "meshes/c3d_beetle.obj"));
  Mesh b = shuffle(a, 2).mesh;
  for (size_t i = 0; i < b.positions.size(); i += 7) b.positions[i] += 1e-3 * double(i % 5);
  MatchOptions one;
  one.threads = 1;
  MatchOptions two;
  two.threads = 2;
  Matching x = match_meshes(a, b, one), y = match_meshes(a, b, two);
  EXPECT_EQ(x.vertex_a_to_b, y.vertex_a_to_b);
  EXPECT_EQ(x.face_a_to_b, y.face_a_to_b);
}

}  // namespace
}  // namespace mvcs::core::matching
