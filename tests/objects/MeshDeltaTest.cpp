#include "objects/MeshDelta.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numeric>
#include <random>

#include "core/MeshFile.h"
#include "objects/CorruptObject.h"
#include "objects/MeshSnapshot.h"
#include "tests/SharedData.h"

namespace mvcs::objects {
namespace {

using test::load_mesh;

// Encodes, decodes and applies, as the store does.
core::Mesh round_trip(const core::Mesh* parent, const core::Mesh& child, MeshDelta* out = nullptr,
                      size_t* bytes = nullptr) {
  // A stored delta with a parent always names its base; any id serves here.
  MeshDelta d = compute_delta(parent, child, parent ? std::optional(ObjectId{}) : std::nullopt, 0);
  d.result = mesh_content_id(child);
  std::string enc = encode_delta(d);
  if (bytes) *bytes = enc.size();
  MeshDelta back = decode_delta(enc);
  if (out) *out = back;
  return apply_delta(parent, back);
}

TEST(MeshDelta, FirstVersionRebuildsExactly) {
  core::Mesh m = load_mesh("meshes/c3d_spot.obj");
  MeshDelta d;
  EXPECT_EQ(round_trip(nullptr, m, &d), m);
  EXPECT_EQ(d.faces_added, m.face_count());
  EXPECT_EQ(d.faces_deleted, 0u);
}

TEST(MeshDelta, OneMovedVertexReplacesOnlyItsFaces) {
  core::Mesh a = load_mesh("meshes/c3d_spot.obj");
  core::Mesh b = a;
  uint32_t v = 1234;
  b.positions[3 * v] += 0.01;
  size_t valence = std::count(a.corner_vertices.begin(), a.corner_vertices.end(), v);
  MeshDelta d;
  size_t bytes = 0;
  EXPECT_EQ(round_trip(&a, b, &d, &bytes), b);
  EXPECT_EQ(d.faces_added, valence);
  EXPECT_EQ(d.faces_deleted, valence);
  EXPECT_LT(bytes, 1024u) << "a one-vertex edit must cost bytes in proportion to the change";
}

TEST(MeshDelta, ReorderingAndRotatingIsNoChangeOfFaces) {
  core::Mesh a = load_mesh("meshes/igl_cube_40k.obj");
  // Shuffle vertices and faces, rotate every face's corners: the same faces, other arrays.
  std::mt19937 rng(7);
  std::vector<uint32_t> vperm(a.vertex_count());
  std::iota(vperm.begin(), vperm.end(), 0);
  std::shuffle(vperm.begin(), vperm.end(), rng);
  std::vector<uint32_t> fperm(a.face_count());
  std::iota(fperm.begin(), fperm.end(), 0);
  std::shuffle(fperm.begin(), fperm.end(), rng);
  core::Mesh b = a;
  b.positions.assign(a.positions.size(), 0);
  std::vector<uint32_t> where(a.vertex_count());
  for (uint32_t i = 0; i < vperm.size(); ++i) {
    where[vperm[i]] = i;
    for (int k = 0; k < 3; ++k) b.positions[3 * i + k] = a.positions[3 * vperm[i] + k];
  }
  b.face_offsets = {0};
  b.corner_vertices.clear();
  std::vector<uint32_t> tex;
  for (uint32_t f : fperm) {
    uint32_t n = a.face_size(f), o = a.face_offsets[f];
    for (uint32_t k = 0; k < n; ++k) {
      uint32_t c = o + (k + 1) % n;
      b.corner_vertices.push_back(where[a.corner_vertices[c]]);
      if (!a.corner_texcoords.empty()) tex.push_back(a.corner_texcoords[c]);
    }
    b.face_offsets.push_back(uint32_t(b.corner_vertices.size()));
  }
  b.corner_texcoords = tex;
  b.corner_normals.clear();
  a.corner_normals.clear();
  a.normals.clear();
  b.normals.clear();
  for (auto* s : {&b.face_objects, &b.face_groups, &b.face_materials, &b.face_smoothing})
    if (!s->empty()) {
      std::vector<uint32_t> o(*s);
      for (size_t i = 0; i < fperm.size(); ++i) (*s)[i] = o[fperm[i]];
    }
  MeshDelta d;
  EXPECT_EQ(round_trip(&a, b, &d), b);
  EXPECT_EQ(d.faces_added, 0u);
  EXPECT_EQ(d.faces_deleted, 0u);
}

TEST(MeshDelta, KeepsDuplicateFacesAndIsolatedVertices) {
  core::Mesh a = core::read_mesh("OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n9 9 9\n0 0 0\n3 0 1 2\n3 0 1 2\n3 4 1 2\n",
                                 core::MeshFormat::Off, "dup.off");
  core::Mesh b = a;
  b.face_offsets.pop_back();
  b.corner_vertices.resize(6);  // drop the third face: one of two identical faces goes
  MeshDelta d;
  EXPECT_EQ(round_trip(&a, b, &d), b);
  // Faces 0, 1 and 2 are the same face (vertex 4 repeats vertex 0's position): one is gone.
  EXPECT_EQ(d.faces_added, 0u);
  EXPECT_EQ(d.faces_deleted, 1u);
  EXPECT_EQ(round_trip(&b, a), a);
}

TEST(MeshDelta, BoxshipHistoryRebuildsEveryVersion) {
  std::optional<core::Mesh> prev;
  for (int i = 0; i <= 306; i += 3) {
    char name[64];
    std::snprintf(name, sizeof name, "workflows/boxship/%04d.obj", i);
    core::Mesh m = load_mesh(name);
    ASSERT_EQ(round_trip(prev ? &*prev : nullptr, m), m) << name;
    prev = std::move(m);
  }
}

TEST(MeshDelta, CorruptBytesAreRejectedNotTrusted) {
  core::Mesh a = load_mesh("meshes/c3d_suzanne.obj");
  core::Mesh b = a;
  b.positions[0] += 1;
  MeshDelta d = compute_delta(&a, b, ObjectId{}, 0);
  std::string enc = encode_delta(d);
  std::mt19937 rng(3);
  int rejected = 0;
  for (int trial = 0; trial < 400; ++trial) {
    std::string bad = enc;
    if (trial % 2) bad.resize(rng() % bad.size());
    else bad[rng() % bad.size()] ^= char(1 + rng() % 255);
    try {
      core::Mesh out = apply_delta(&a, decode_delta(bad));
      (void)out;  // a flip in a value byte can decode to another valid mesh
    } catch (const CorruptObject&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 200);
}

}  // namespace
}  // namespace mvcs::objects
