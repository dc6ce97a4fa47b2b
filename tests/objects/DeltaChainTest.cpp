#include "objects/DeltaChain.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/MeshFile.h"
#include "objects/CorruptObject.h"
#include "objects/MeshSnapshot.h"
#include "objects/RecordCopy.h"
#include "tests/SharedData.h"

namespace mvcs::objects {
namespace {

// The stored deltas of a sequence of versions, each against the one before it, as the
// store writes and reads them.
std::vector<MeshDelta> stored_deltas(const std::vector<core::Mesh>& versions) {
  std::vector<MeshDelta> out;
  for (size_t i = 0; i < versions.size(); ++i) {
    const core::Mesh* parent = i ? &versions[i - 1] : nullptr;
    MeshDelta d = compute_delta(parent, versions[i], parent ? std::optional(ObjectId{}) : std::nullopt, i);
    d.result = mesh_content_id(versions[i]);
    out.push_back(decode_delta(encode_delta(d)));
  }
  return out;
}

// Every version rebuilt from every earlier one (and from nothing) in one pass equals the
// version itself, and what applying the deltas one at a time gives.
void expect_every_chain_rebuilds(const std::vector<core::Mesh>& versions, size_t stride = 1) {
  std::vector<MeshDelta> deltas = stored_deltas(versions);
  for (size_t to = 0; to < versions.size(); ++to)
    for (size_t from = 0; from <= to; from += stride) {
      // Rebuild version `to` from version from-1 (from == 0: the empty mesh).
      std::vector<const MeshDelta*> chain;
      for (size_t k = from; k <= to; ++k) chain.push_back(&deltas[k]);
      const core::Mesh* base = from ? &versions[from - 1] : nullptr;
      ASSERT_EQ(apply_chain(base, chain), versions[to]) << "version " << to << " from " << from;
    }
}

// A random OBJ, evolving: vertices move, appear in the middle and disappear; faces come
// and go and change order; texcoords, normals, groups, materials and smoothing are used
// by some versions and not by others; a vertex is sometimes written twice.
class EvolvingObj {
 public:
  explicit EvolvingObj(uint32_t seed) : rng_(seed) {
    for (int i = 0; i < 60; ++i) vertices_.push_back({coord(), coord(), coord()});
    for (int i = 0; i < 40; ++i) add_face();
  }

  core::Mesh next() {
    std::uniform_int_distribution<int> pick(0, 9);
    for (int e = 0; e < 1 + pick(rng_) % 4; ++e) edit(pick(rng_));
    return core::read_mesh(text(), core::MeshFormat::Obj, "evolving.obj");
  }

 private:
  struct Face {
    std::vector<int> corners;
    int group = 0, material = 0, smooth = 0;
  };
  double coord() { return std::uniform_int_distribution<int>(-1000, 1000)(rng_) / 100.0; }
  int below(size_t n) { return std::uniform_int_distribution<int>(0, int(n) - 1)(rng_); }
  void add_face() {
    Face f;
    int n = 3 + below(3);
    for (int k = 0; k < n; ++k) f.corners.push_back(below(vertices_.size()));
    f.group = below(3);
    f.material = below(2);
    f.smooth = below(2);
    faces_.insert(faces_.begin() + below(faces_.size() + 1), f);
  }
  void edit(int kind) {
    switch (kind) {
      case 0: case 1:  // move a few vertices
        for (int k = 0; k < 3; ++k) vertices_[below(vertices_.size())][below(3)] = coord();
        break;
      case 2:  // faces go
        for (int k = 0; k < 3 && faces_.size() > 4; ++k) faces_.erase(faces_.begin() + below(faces_.size()));
        break;
      case 3:  // faces come
        for (int k = 0; k < 3; ++k) add_face();
        break;
      case 4: {  // a vertex appears in the middle; faces after it renumber
        int at = below(vertices_.size() + 1);
        vertices_.insert(vertices_.begin() + at, {coord(), coord(), coord()});
        for (Face& f : faces_)
          for (int& c : f.corners) c += c >= at;
        break;
      }
      case 5: {  // a vertex disappears with its faces
        int gone = below(vertices_.size());
        std::erase_if(faces_, [&](const Face& f) { return std::count(f.corners.begin(), f.corners.end(), gone); });
        vertices_.erase(vertices_.begin() + gone);
        for (Face& f : faces_)
          for (int& c : f.corners) c -= c > gone;
        break;
      }
      case 6:  // a block of faces moves
        if (faces_.size() > 8) std::rotate(faces_.begin(), faces_.begin() + below(faces_.size()), faces_.end());
        break;
      case 7:  // texcoords or normals switched on or off
        (below(2) ? texcoords_ : normals_) ^= true;
        break;
      case 8:  // groups, materials or smoothing switched on or off, or renamed
        switch (below(4)) {
          case 0: groups_ ^= true; break;
          case 1: materials_ ^= true; break;
          case 2: smoothing_ ^= true; break;
          default: ++rename_;
        }
        break;
      default:  // a vertex written twice: a face takes the copy
        vertices_.push_back(vertices_[below(vertices_.size())]);
        faces_[below(faces_.size())].corners[0] = int(vertices_.size()) - 1;
    }
  }
  std::string text() const {
    std::string s;
    for (const auto& v : vertices_)
      s += "v " + std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    if (texcoords_)
      for (size_t i = 0; i < vertices_.size(); ++i) s += "vt " + std::to_string(vertices_[i][0]) + " 0.5\n";
    if (normals_) s += "vn 0 0 1\nvn 0 1 0\n";
    int group = -1, material = -1, smooth = -1;
    for (const Face& f : faces_) {
      if (groups_ && f.group != group) s += "g part" + std::to_string((group = f.group) + rename_) + "\n";
      if (materials_ && f.material != material) s += "usemtl m" + std::to_string(material = f.material) + "\n";
      if (smoothing_ && f.smooth != smooth) s += "s " + std::to_string(smooth = f.smooth) + "\n";
      s += "f";
      for (int c : f.corners) {
        s += " " + std::to_string(c + 1);
        if (texcoords_ || normals_) s += "/" + (texcoords_ ? std::to_string(c + 1) : std::string());
        if (normals_) s += "/" + std::to_string(1 + c % 2);
      }
      s += "\n";
    }
    return s;
  }

  std::mt19937 rng_;
  std::vector<std::array<double, 3>> vertices_;
  std::vector<Face> faces_;
  bool texcoords_ = true, normals_ = false, groups_ = true, materials_ = false, smoothing_ = false;
  int rename_ = 0;
};

TEST(DeltaChain, RandomEditChainsRebuildEveryVersionFromEveryBase) {
  int with_texcoords = 0, with_groups = 0;
  for (uint32_t seed = 1; seed <= 12; ++seed) {
    EvolvingObj obj(seed);
    std::vector<core::Mesh> versions;
    for (int i = 0; i < 30; ++i) versions.push_back(obj.next());
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_every_chain_rebuilds(versions);
    for (const core::Mesh& v : versions) {
      with_texcoords += !v.corner_texcoords.empty();
      with_groups += !v.face_groups.empty();
    }
  }
  const int all = 12 * 30;  // the chains switch fields on and off along the way
  EXPECT_GT(with_texcoords, 0);
  EXPECT_LT(with_texcoords, all);
  EXPECT_GT(with_groups, 0);
  EXPECT_LT(with_groups, all);
}

TEST(DeltaChain, BoxshipWorkflowRebuildsFromAnyEarlierStep) {
  std::vector<core::Mesh> versions;
  for (int i = 0; i <= 306; i += 6) versions.push_back(test::load_mesh(test::boxship(i)));
  expect_every_chain_rebuilds(versions, 5);
}

TEST(DeltaChain, RealHistoriesRebuildFromAnyEarlierVersion) {
  const std::pair<const char*, const char*> histories[] = {{"minetest_game_chest_open", ".obj"},
                                                           {"minetest_game_door_a", ".obj"},
                                                           {"prusa-i3_x-carriage", ".obj"},
                                                           {"mendel90_sturdy_x_carriage", ".stl"}};
  for (auto [name, ext] : histories) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(test::shared_data() / "histories" / name))
      if (e.path().extension() == ext) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    ASSERT_GE(files.size(), 4u) << name;
    std::vector<core::Mesh> versions;
    for (const auto& f : files) versions.push_back(test::load_mesh(f));
    SCOPED_TRACE(name);
    expect_every_chain_rebuilds(versions);
  }
}

// Deltas written by hand: each copies its base's vertices in shuffled stretches (with
// `twice`, some of them twice, overlapping others), adds vertices between them, keeps every face and adds a
// few that use vertices of its own version. Every chain of them must give what the
// deltas say one at a time, with faces taking the first copy of a vertex.
class ShuffledDeltas {
 public:
  ShuffledDeltas(uint32_t seed, bool twice) : rng_(seed), twice_(twice) {}

  MeshDelta next(const core::Mesh& parent) {
    MeshDelta d = compute_delta(&parent, parent, ObjectId{}, 1);  // everything copied
    const uint32_t n = uint32_t(parent.vertex_count());
    std::vector<uint32_t> cuts{0, n};
    for (int i = 0; i < 6; ++i) cuts.push_back(pick(n));
    std::sort(cuts.begin(), cuts.end());
    std::vector<Run> copies;
    for (size_t i = 0; i + 1 < cuts.size(); ++i)
      if (cuts[i + 1] > cuts[i]) copies.push_back({cuts[i + 1] - cuts[i], false, cuts[i]});
    std::shuffle(copies.begin(), copies.end(), rng_);
    for (int k = 0; twice_ && k < 3; ++k) {  // a part of the base copied again, anywhere
      const uint32_t start = pick(n), length = 1 + pick(std::min(n - start, 40u));
      copies.insert(copies.begin() + pick(uint32_t(copies.size()) + 1), Run{length, false, start});
    }
    d.vertex_runs.clear();
    d.added.positions.clear();
    for (const Run& r : copies) {
      d.vertex_runs.push_back(r);
      const uint32_t fresh = pick(3);
      if (fresh) d.vertex_runs.push_back({fresh, true, 0});
      for (uint32_t k = 0; k < 3 * fresh; ++k) d.added.positions.push_back(double(pick(1000)));
    }
    const uint32_t child_vertices = uint32_t(runs_total(d.vertex_runs)), new_faces = 1 + pick(3);
    d.face_runs = {Run{uint32_t(parent.face_count()), false, 0}, Run{new_faces, true, 0}};
    d.added.face_offsets = {0};
    d.added.corner_vertices.clear();
    for (uint32_t f = 0; f < new_faces; ++f) {
      for (int k = 0; k < 3; ++k) d.added.corner_vertices.push_back(pick(child_vertices));
      d.added.face_offsets.push_back(uint32_t(d.added.corner_vertices.size()));
    }
    return d;
  }

  // What `d` makes of `parent`, as its format says, written out here.
  static core::Mesh expected(const core::Mesh& parent, const MeshDelta& d) {
    core::Mesh m = parent;
    m.positions.clear();
    uint32_t fresh = 0;
    for (const Run& r : d.vertex_runs)
      for (uint32_t i = 0; i < r.length; ++i) {
        const auto& from = r.added ? d.added.positions : parent.positions;
        const size_t v = r.added ? fresh++ : r.parent_start + i;
        m.positions.insert(m.positions.end(), from.begin() + 3 * v, from.begin() + 3 * v + 3);
      }
    const std::vector<uint32_t> to_child = parent_to_child(d.vertex_runs, parent.vertex_count());
    for (uint32_t& v : m.corner_vertices) v = to_child[v];
    for (size_t f = 0; f < d.added.face_count(); ++f) {
      for (uint32_t c = d.added.face_offsets[f]; c < d.added.face_offsets[f + 1]; ++c)
        m.corner_vertices.push_back(d.added.corner_vertices[c]);
      m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
    }
    return m;
  }

 private:
  uint32_t pick(uint32_t n) { return n ? std::uniform_int_distribution<uint32_t>(0, n - 1)(rng_) : 0; }

  std::mt19937 rng_;
  bool twice_;
};

TEST(DeltaChain, ShuffledAndDuplicatedCopiesRebuildAsTheDeltasSay) {
  for (bool twice : {false, true})
    for (uint32_t seed = 1; seed <= 20; ++seed) {
      SCOPED_TRACE(std::string(twice ? "parts copied twice" : "shuffled") + ", seed " + std::to_string(seed));
      ShuffledDeltas gen(seed, twice);
      const core::Mesh suzanne = test::load_mesh("meshes/c3d_suzanne.obj");
      core::Mesh base;  // its vertices and faces only
      base.positions = suzanne.positions;
      base.face_offsets = suzanne.face_offsets;
      base.corner_vertices = suzanne.corner_vertices;
      std::vector<core::Mesh> versions{base};
      std::vector<MeshDelta> deltas;
      for (int i = 0; i < 12; ++i) {
        deltas.push_back(gen.next(versions.back()));
        versions.push_back(ShuffledDeltas::expected(versions.back(), deltas.back()));
        ASSERT_EQ(apply_delta(&versions[i], deltas.back()), versions.back()) << "delta " << i;
      }
      for (size_t from = 0; from < deltas.size(); ++from)
        for (size_t to = from; to < deltas.size(); ++to) {
          std::vector<const MeshDelta*> chain;
          for (size_t k = from; k <= to; ++k) chain.push_back(&deltas[k]);
          ASSERT_EQ(apply_chain(&versions[from], chain), versions[to + 1]) << "version " << to + 1 << " from " << from;
        }
    }
}

TEST(DeltaChain, AChainThatDoesNotFitItsBaseIsRejected) {
  core::Mesh a = test::load_mesh("meshes/c3d_suzanne.obj"), b = a, c = a;  // c: a face fewer
  b.positions[0] += 1;
  c.face_offsets.pop_back();
  c.corner_vertices.resize(c.face_offsets.back());
  std::vector<MeshDelta> deltas = stored_deltas({a, b, c});
  const MeshDelta* wrong_base[] = {&deltas[1], &deltas[2]};
  EXPECT_THROW(apply_chain(&c, wrong_base), CorruptObject);
  const MeshDelta* first_twice[] = {&deltas[0], &deltas[0]};
  EXPECT_THROW(apply_chain(nullptr, first_twice), CorruptObject);
}

TEST(DeltaChain, AFaceKeepsTheFirstCopyOfItsVertexAlongTheChain) {
  // Version 1 copies vertex 0 twice (to 0 and 3); a copied face takes the first copy.
  // Version 2 drops that copy and keeps the other, and still copies the face: applied
  // delta by delta that fails (the face's vertex was not kept), so the chain must too.
  core::Mesh base = core::read_mesh("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", core::MeshFormat::Obj, "t.obj");
  MeshDelta d1 = compute_delta(&base, base, ObjectId{}, 1);
  d1.vertex_runs = {objects::Run{3, false, 0}, objects::Run{1, false, 0}};
  MeshDelta d2 = d1;
  d2.parent.vertices = 4;
  d2.vertex_runs = {objects::Run{3, false, 1}};
  core::Mesh v1 = apply_delta(&base, d1);
  ASSERT_EQ(v1.vertex_count(), 4u);
  EXPECT_THROW(apply_delta(&v1, d2), CorruptObject);
  const MeshDelta* chain[] = {&d1, &d2};
  EXPECT_THROW(apply_chain(&base, chain), CorruptObject);
}

}  // namespace
}  // namespace mvcs::objects
