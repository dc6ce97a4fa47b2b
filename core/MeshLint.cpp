#include "core/MeshLint.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace mvcs::core {

LintReport lint_mesh(const Mesh& m, const LintOptions& o) {
  LintReport r;
  size_t nv = m.vertex_count();
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (size_t v = 0; v < nv; ++v) {
    const double* p = &m.positions[3 * v];
    if (std::isnan(p[0]) || std::isnan(p[1]) || std::isnan(p[2])) {
      if (r.nan_vertices++ < o.max_examples) r.nan_examples.push_back(uint32_t(v));
      continue;
    }
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  double diag2 = 0;
  for (int a = 0; a < 3; ++a)
    if (hi[a] >= lo[a]) diag2 += (hi[a] - lo[a]) * (hi[a] - lo[a]);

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
      double nx = 0, ny = 0, nz = 0;  // Newell's normal: twice the area vector
      for (uint32_t k = 0; k < n; ++k) {
        const double* p = &m.positions[3 * size_t(m.corner_vertices[b + k])];
        const double* q = &m.positions[3 * size_t(m.corner_vertices[b + (k + 1) % n])];
        nx += (p[1] - q[1]) * (p[2] + q[2]);
        ny += (p[2] - q[2]) * (p[0] + q[0]);
        nz += (p[0] - q[0]) * (p[1] + q[1]);
      }
      double len = std::sqrt(nx * nx + ny * ny + nz * nz);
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
