#include "core/matching/MeshDiff.h"

#include <cmath>
#include <cstring>
#include <optional>
#include <string_view>

#include "core/UnionFind.h"

namespace mvcs::core::matching {
namespace {

// The rotation r with partner(a corner k) == b corner k + r for every k, if any.
std::optional<uint32_t> corner_rotation(const MeshGraph& a, const MeshGraph& b, const Matching& m, uint32_t fa,
                                        uint32_t fb) {
  auto ca = a.corners(fa), cb = b.corners(fb);
  const size_t n = ca.size();
  if (cb.size() != n || n == 0) return std::nullopt;
  int32_t first = m.vertex_a_to_b[ca[0]];
  for (size_t r = 0; r < n; ++r) {
    if (static_cast<int32_t>(cb[r]) != first) continue;
    bool ok = true;
    for (size_t k = 0; k < n && ok; ++k) ok = m.vertex_a_to_b[ca[k]] == static_cast<int32_t>(cb[(k + r) % n]);
    if (ok) return static_cast<uint32_t>(r);
  }
  return std::nullopt;
}

bool same_values(const std::vector<double>& pool, size_t dim, uint32_t i, const std::vector<double>& pool2,
                 size_t dim2, uint32_t j) {
  bool ai = i != kNone, bj = j != kNone;
  if (ai != bj) return false;
  if (!ai) return true;
  if (dim != dim2) return false;
  for (size_t d = 0; d < dim; ++d)
    if (std::memcmp(&pool[i * dim + d], &pool2[j * dim2 + d], sizeof(double)) != 0) return false;
  return true;
}

std::string_view name_of(const Mesh& m, const std::vector<uint32_t>& ids, uint32_t f) {
  if (ids.empty() || ids[f] == kNone || ids[f] >= m.names.size()) return {};
  return m.names[ids[f]];
}

bool attributes_equal(const Mesh& a, const Mesh& b, uint32_t fa, uint32_t fb, uint32_t rot) {
  const uint32_t n = a.face_size(fa);
  const uint32_t oa = a.face_offsets[fa], ob = b.face_offsets[fb];
  auto corner = [](const std::vector<uint32_t>& v, uint32_t c) { return v.empty() ? kNone : v[c]; };
  for (uint32_t k = 0; k < n; ++k) {
    uint32_t ka = oa + k, kb = ob + (k + rot) % n;
    if (!same_values(a.texcoords, a.texcoord_dim, corner(a.corner_texcoords, ka), b.texcoords, b.texcoord_dim,
                     corner(b.corner_texcoords, kb)))
      return false;
    if (!same_values(a.normals, 3, corner(a.corner_normals, ka), b.normals, 3, corner(b.corner_normals, kb)))
      return false;
  }
  if (name_of(a, a.face_materials, fa) != name_of(b, b.face_materials, fb)) return false;
  if (name_of(a, a.face_groups, fa) != name_of(b, b.face_groups, fb)) return false;
  if (name_of(a, a.face_objects, fa) != name_of(b, b.face_objects, fb)) return false;
  uint32_t sa = a.face_smoothing.empty() ? 0 : a.face_smoothing[fa];
  uint32_t sb = b.face_smoothing.empty() ? 0 : b.face_smoothing[fb];
  return sa == sb;
}

bool same_position(const MeshGraph& a, uint32_t u, const MeshGraph& b, uint32_t w) {
  return std::memcmp(&a.mesh->positions[3 * u], &b.mesh->positions[3 * w], 3 * sizeof(double)) == 0 ||
         a.position(u) == b.position(w);
}

}  // namespace

MeshDiff describe_matching(const MeshGraph& a, const MeshGraph& b, const Matching& m) {
  MeshDiff d;
  d.a_vertices = a.vertex_count();
  d.a_faces = a.face_count();
  d.b_vertices = b.vertex_count();
  d.b_faces = b.face_count();
  d.cost = m.cost;
  std::vector<uint8_t> moved_a(a.vertex_count(), 0);
  for (uint32_t u = 0; u < a.vertex_count(); ++u) {
    int32_t w = m.vertex_a_to_b[u];
    if (w == kUnmatched) {
      d.vertices_deleted.push_back(u);
      continue;
    }
    d.vertex_matches.emplace_back(u, static_cast<uint32_t>(w));
    if (!same_position(a, u, b, static_cast<uint32_t>(w))) {
      double dist = geometry::distance(a.position(u), b.position(static_cast<uint32_t>(w)));
      d.vertices_moved.push_back({u, static_cast<uint32_t>(w), dist});
      if (std::isfinite(dist)) d.max_move = std::max(d.max_move, dist);
      moved_a[u] = 1;
    }
  }
  for (uint32_t w = 0; w < b.vertex_count(); ++w)
    if (m.vertex_b_to_a[w] == kUnmatched) d.vertices_added.push_back(w);

  std::vector<uint8_t> changed_a(a.face_count(), 0), changed_b(b.face_count(), 0);
  for (uint32_t f = 0; f < a.face_count(); ++f) {
    int32_t g = m.face_a_to_b[f];
    if (g == kUnmatched) {
      changed_a[f] = 1;
      continue;
    }
    d.face_matches.emplace_back(f, static_cast<uint32_t>(g));
    auto rot = corner_rotation(a, b, m, f, static_cast<uint32_t>(g));
    if (!rot) {
      changed_a[f] = changed_b[g] = 1;
      continue;
    }
    if (!attributes_equal(*a.mesh, *b.mesh, f, static_cast<uint32_t>(g), *rot)) {
      d.faces_attributes_changed.emplace_back(f, static_cast<uint32_t>(g));
      changed_a[f] = 2;
    }
  }
  for (uint32_t g = 0; g < b.face_count(); ++g)
    if (m.face_b_to_a[g] == kUnmatched) changed_b[g] = 1;
  for (uint32_t f = 0; f < a.face_count(); ++f)
    if (changed_a[f] == 1) d.faces_deleted.push_back(f);
  for (uint32_t g = 0; g < b.face_count(); ++g)
    if (changed_b[g] == 1) d.faces_added.push_back(g);

  // Regions over one vertex set: b's vertices, then a's unmatched ones after them.
  const uint32_t nb = b.vertex_count();
  std::vector<uint32_t> slot(a.vertex_count());
  uint32_t extra = 0;
  for (uint32_t u = 0; u < a.vertex_count(); ++u)
    slot[u] = m.vertex_a_to_b[u] != kUnmatched ? static_cast<uint32_t>(m.vertex_a_to_b[u]) : nb + extra++;
  UnionFind uf(nb + extra);
  std::vector<uint8_t> touched(nb + extra, 0);
  auto mark = [&](std::span<const uint32_t> ids) {
    if (ids.empty()) return;
    for (uint32_t x : ids) {
      touched[x] = 1;
      uf.unite(ids[0], x);
    }
  };
  std::vector<uint32_t> ids;
  for (uint32_t f = 0; f < a.face_count(); ++f) {
    auto c = a.corners(f);
    bool moved = false;
    for (uint32_t u : c) moved |= moved_a[u] != 0;
    if (!changed_a[f] && !moved) continue;
    ids.clear();
    for (uint32_t u : c) ids.push_back(slot[u]);
    mark(ids);
  }
  for (uint32_t g = 0; g < b.face_count(); ++g) {
    if (!changed_b[g]) continue;
    auto c = b.corners(g);
    mark(c);
  }
  for (uint32_t x = 0; x < nb + extra; ++x)
    if (touched[x] && uf.find(x) == x) ++d.regions;
  return d;
}

MeshDiff diff_meshes(const Mesh& a, const Mesh& b, const MatchOptions& options) {
  auto [ga, gb] = build_mesh_graphs(a, b, options.threads);
  return describe_matching(ga, gb, match_graphs(ga, gb, options));
}

}  // namespace mvcs::core::matching
