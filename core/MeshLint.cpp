#include "core/MeshLint.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/geometry/Box.h"
#include "core/geometry/Polygon.h"

namespace mvcs::core {

LintReport lint_mesh(const Mesh& m, const LintOptions& o) {
  LintReport r;
  size_t nv = m.vertex_count();
  geometry::Box box;
  for (size_t v = 0; v < nv; ++v) {
    const geometry::Vec3 p = geometry::position(m, uint32_t(v));
    if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) {
      if (r.nan_vertices++ < o.max_examples) r.nan_examples.push_back(uint32_t(v));
      continue;
    }
    box.add(p);
  }
  const geometry::Vec3 extent = box.extent();
  const double diag2 = geometry::dot(extent, extent);

  std::vector<bool> used(nv, false);
  std::unordered_map<uint64_t, uint32_t> edge_faces;
  edge_faces.reserve(m.corner_count());
  std::vector<uint32_t> distinct;
  for (size_t f = 0; f < m.face_count(); ++f) {
    uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1], n = e - b;
    distinct.assign(m.corner_vertices.begin() + b, m.corner_vertices.begin() + e);
    for (uint32_t v : distinct) used[v] = true;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    bool degenerate = distinct.size() < 3;
    if (!degenerate) {
      double len = geometry::norm(geometry::newell_normal(m, uint32_t(f)));  // twice the area
      degenerate = !(len > o.area_epsilon * diag2);  // NaN counts as degenerate too
    }
    if (degenerate && r.degenerate_faces++ < o.max_examples) r.degenerate_examples.push_back(uint32_t(f));
    // Each undirected edge once per face, even if the face repeats it.
    std::vector<uint64_t> edges;
    for (uint32_t k = 0; k < n; ++k) {
      uint32_t a = m.corner_vertices[b + k], c = m.corner_vertices[b + (k + 1) % n];
      if (a == c) continue;
      edges.push_back(uint64_t(std::min(a, c)) << 32 | std::max(a, c));
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (uint64_t key : edges)
      if (++edge_faces[key] == 3 && r.nonmanifold_edges++ < o.max_examples)
        r.nonmanifold_examples.emplace_back(uint32_t(key >> 32), uint32_t(key));
  }
  for (const auto& pl : m.polylines)
    for (uint32_t v : pl.vertices) used[v] = true;
  for (size_t v = 0; v < nv; ++v)
    if (!used[v] && r.unreferenced_vertices++ < o.max_examples) r.unreferenced_examples.push_back(uint32_t(v));
  return r;
}

}  // namespace mvcs::core
