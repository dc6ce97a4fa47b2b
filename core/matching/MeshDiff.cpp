#include "core/matching/MeshDiff.h"

#include <cmath>
#include <optional>
#include <string_view>

#include "core/UnionFind.h"
#include "core/matching/ElementChange.h"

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

}  // namespace

MeshDiff describe_matching(const MeshGraph& a, const MeshGraph& b, const Matching& m, const DiffOptions& diff) {
  MeshDiff d;
  d.a_vertices = a.vertex_count();
  d.a_faces = a.face_count();
  d.b_vertices = b.vertex_count();
  d.b_faces = b.face_count();
  d.cost = m.cost;
  const ElementChange change(*a.mesh, *b.mesh), tolerant(*a.mesh, *b.mesh, diff.tolerance);
  const bool attributes = !diff.ignore_attributes;
  std::vector<uint8_t> moved_a(a.vertex_count(), 0);  // moved or with changed attributes, for regions
  for (uint32_t u = 0; u < a.vertex_count(); ++u) {
    int32_t w = m.vertex_a_to_b[u];
    if (w == kUnmatched) {
      d.vertices_deleted.push_back(u);
      continue;
    }
    d.vertex_matches.emplace_back(u, static_cast<uint32_t>(w));
    const VertexChange c = change.vertex(u, static_cast<uint32_t>(w));
    if (c.position) {
      double dist = geometry::distance(a.position(u), b.position(static_cast<uint32_t>(w)));
      d.vertices_moved.push_back({u, static_cast<uint32_t>(w), dist});
      if (std::isfinite(dist)) d.max_move = std::max(d.max_move, dist);
    }
    if (!attributes) {
      moved_a[u] = c.position;
      continue;
    }
    if (c.attributes()) d.vertices_attributes_changed.emplace_back(u, static_cast<uint32_t>(w));
    moved_a[u] = c.position || (c.attributes() && tolerant.vertex(u, static_cast<uint32_t>(w)).attributes());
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
    if (attributes && change.face(f, static_cast<uint32_t>(g), *rot).any()) {
      d.faces_attributes_changed.emplace_back(f, static_cast<uint32_t>(g));
      if (tolerant.face(f, static_cast<uint32_t>(g), *rot).any()) changed_a[f] = 2;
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

MeshDiff diff_meshes(const Mesh& a, const Mesh& b, const MatchOptions& options, const DiffOptions& diff) {
  auto [ga, gb] = build_mesh_graphs(a, b, options.threads);
  Alignment alignment = find_alignment(ga, gb, options.align);
  if (alignment.empty()) return describe_matching(ga, gb, match_graphs(ga, gb, options), diff);
  const Mesh aligned = aligned_mesh(ga, gb, alignment, options.align);
  const MeshGraph g = build_mesh_graph(aligned);
  MeshDiff d = describe_matching(g, gb, match_graphs(g, gb, options), diff);
  d.alignment = std::move(alignment);
  return d;
}

}  // namespace mvcs::core::matching
