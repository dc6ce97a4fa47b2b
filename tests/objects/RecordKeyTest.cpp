#include "objects/RecordKey.h"

#include <gtest/gtest.h>

#include <random>

#include "objects/MeshRecords.h"
#include "tests/SharedData.h"

namespace mvcs::objects {
namespace {

// A parent of keys drawn from a few values (so duplicates abound) and a child made by
// random insertions, deletions and replacements.
std::pair<std::vector<RecordKey>, std::vector<RecordKey>> edited_keys(std::mt19937& rng) {
  std::uniform_int_distribution<int> value(0, 40), op(0, 9);
  std::vector<RecordKey> parent(300 + rng() % 200), child;
  for (auto& k : parent) k = {uint64_t(value(rng)), 7};
  for (const RecordKey& k : parent) {
    switch (op(rng)) {
      case 0: break;                                           // deleted
      case 1: child.push_back({uint64_t(value(rng)), 7}); break;  // replaced
      case 2: child.push_back(k), child.push_back({uint64_t(value(rng)), 7}); break;  // inserted after
      default: child.push_back(k);
    }
  }
  return {parent, child};
}

// The lazy matching gives the eager one's result whatever the cheap check says, as long
// as it says yes only for equal records; and it asks for keys only where it needs them.
TEST(RecordKey, LazyMatchingEqualsTheEagerOne) {
  std::mt19937 rng(11);
  for (int round = 0; round < 50; ++round) {
    auto [parent, child] = edited_keys(rng);
    const std::vector<uint32_t> eager = match_records(parent, child);
    std::bernoulli_distribution says(round % 2 ? 0.9 : 0.3);
    size_t asked = 0;
    const std::vector<uint32_t> lazy = match_records(
        parent.size(), child.size(),
        [&](uint32_t c, uint32_t p) { return child[c] == parent[p] && says(rng); },
        [&](uint32_t p) { return ++asked, parent[p]; }, [&](uint32_t c) { return ++asked, child[c]; });
    EXPECT_EQ(lazy, eager) << "round " << round;
  }
  // Nothing changed and the check always sees it: no key is computed at all.
  std::vector<RecordKey> same(1000);
  for (size_t i = 0; i < same.size(); ++i) same[i] = {i, 1};
  size_t asked = 0;
  auto m = match_records(
      same.size(), same.size(), [&](uint32_t c, uint32_t p) { return same[c] == same[p]; },
      [&](uint32_t p) { return ++asked, same[p]; }, [&](uint32_t c) { return ++asked, same[c]; });
  EXPECT_EQ(m, match_records(same, same));
  EXPECT_EQ(asked, 0u);
}

// The direct checks say yes only for equal records: over a real mesh and an edit of it.
TEST(RecordKey, DirectChecksImplyEqualRecords) {
  const core::Mesh a = test::load_mesh("meshes/c3d_spot.obj");
  core::Mesh b = a;
  for (size_t v = 0; v < b.vertex_count(); v += 97) b.positions[3 * v] += 1e-3;
  size_t same_faces = 0;
  for (size_t f = 0; f < a.face_count(); ++f) {
    const bool direct = same_face_as_stored(a, f, b, f);
    EXPECT_EQ(direct, face_record(a, f) == face_record(b, f)) << "face " << f;
    same_faces += direct;
    EXPECT_TRUE(same_face_as_stored(a, f, a, f));
  }
  EXPECT_GT(same_faces, a.face_count() / 2);
  EXPECT_LT(same_faces, a.face_count());
  for (size_t v = 0; v < a.vertex_count(); ++v)
    EXPECT_EQ(same_vertex_record(a, v, b, v), vertex_key(a, v) == vertex_key(b, v)) << "vertex " << v;
  // A rotated copy of a face is the same record but not the same as stored.
  core::Mesh r = a;
  std::rotate(r.corner_vertices.begin(), r.corner_vertices.begin() + 1, r.corner_vertices.begin() + 3);
  if (!r.corner_texcoords.empty())
    std::rotate(r.corner_texcoords.begin(), r.corner_texcoords.begin() + 1, r.corner_texcoords.begin() + 3);
  if (!r.corner_normals.empty())
    std::rotate(r.corner_normals.begin(), r.corner_normals.begin() + 1, r.corner_normals.begin() + 3);
  EXPECT_FALSE(same_face_as_stored(a, 0, r, 0));
  EXPECT_EQ(face_key(a, 0), face_key(r, 0));
}

}  // namespace
}  // namespace mvcs::objects
