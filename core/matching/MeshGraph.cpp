#include "core/matching/MeshGraph.h"

#include <algorithm>
#include <cmath>
#include <thread>

namespace mvcs::core::matching {
namespace {

// CSR from (key, value) pairs: sorts, optionally drops repeats.
void build_csr(std::vector<std::pair<uint32_t, uint32_t>>& pairs, uint32_t keys, bool unique,
               std::vector<uint32_t>& offsets, std::vector<uint32_t>& values) {
  std::sort(pairs.begin(), pairs.end());
  if (unique) pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  offsets.assign(keys + 1, 0);
  for (auto& [k, v] : pairs) ++offsets[k + 1];
  for (uint32_t i = 0; i < keys; ++i) offsets[i + 1] += offsets[i];
  values.resize(pairs.size());
  for (size_t i = 0; i < pairs.size(); ++i) values[i] = pairs[i].second;
}

Vec3 normalized(Vec3 v) {
  double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(n > 0) || !std::isfinite(n)) return {0, 0, 0};
  return {v[0] / n, v[1] / n, v[2] / n};
}

}  // namespace

MeshGraph build_mesh_graph(const Mesh& mesh) {
  MeshGraph g;
  g.mesh = &mesh;
  const uint32_t nv = g.vertex_count(), nf = g.face_count();

  {
    std::vector<std::pair<uint32_t, uint32_t>> vf;
    vf.reserve(mesh.corner_count());
    for (uint32_t f = 0; f < nf; ++f)
      for (uint32_t v : g.corners(f)) vf.emplace_back(v, f);
    build_csr(vf, nv, true, g.vertex_face_offsets, g.vertex_faces);
  }

  // Edges as (min, max, face) triples: sorting groups the faces of each undirected edge.
  struct EdgeFace {
    uint32_t lo, hi, face;
    bool operator<(const EdgeFace& o) const {
      return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : face < o.face;
    }
  };
  std::vector<EdgeFace> edges;
  edges.reserve(mesh.corner_count());
  std::vector<std::pair<uint32_t, uint32_t>> vv;
  vv.reserve(2 * mesh.corner_count());
  g.face_centroids.resize(nf);
  g.face_normals.resize(nf);
  for (uint32_t f = 0; f < nf; ++f) {
    auto c = g.corners(f);
    Vec3 centroid{0, 0, 0}, newell{0, 0, 0};
    for (size_t k = 0; k < c.size(); ++k) {
      uint32_t a = c[k], b = c[(k + 1) % c.size()];
      Vec3 p = g.position(a), q = g.position(b);
      for (int i = 0; i < 3; ++i) centroid[i] += p[i];
      newell[0] += (p[1] - q[1]) * (p[2] + q[2]);
      newell[1] += (p[2] - q[2]) * (p[0] + q[0]);
      newell[2] += (p[0] - q[0]) * (p[1] + q[1]);
      if (a == b) continue;
      edges.push_back({std::min(a, b), std::max(a, b), f});
      vv.emplace_back(a, b);
      vv.emplace_back(b, a);
      double len = std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) +
                             (p[2] - q[2]) * (p[2] - q[2]));
      if (std::isfinite(len)) {
        g.edge_length_sum += len;
        ++g.edge_count;
      }
    }
    if (!c.empty())
      for (int i = 0; i < 3; ++i) centroid[i] /= static_cast<double>(c.size());
    g.face_centroids[f] = centroid;
    g.face_normals[f] = normalized(newell);
  }
  build_csr(vv, nv, true, g.vertex_neighbor_offsets, g.vertex_neighbors);

  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<uint32_t, uint32_t>> ff;
  for (size_t i = 0; i < edges.size();) {
    size_t j = i;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi) ++j;
    for (size_t x = i; x < j; ++x)
      for (size_t y = i; y < j; ++y)
        if (edges[x].face != edges[y].face) ff.emplace_back(edges[x].face, edges[y].face);
    i = j;
  }
  build_csr(ff, nf, true, g.face_neighbor_offsets, g.face_neighbors);

  g.vertex_normals.resize(nv);
  for (uint32_t v = 0; v < nv; ++v) {
    Vec3 n{0, 0, 0};
    for (uint32_t f : g.faces_of(v))
      for (int i = 0; i < 3; ++i) n[i] += g.face_normals[f][i];
    g.vertex_normals[v] = normalized(n);
  }
  return g;
}

std::pair<MeshGraph, MeshGraph> build_mesh_graphs(const Mesh& a, const Mesh& b, unsigned threads) {
  std::pair<MeshGraph, MeshGraph> graphs;
  if (threads < 2) {
    graphs.first = build_mesh_graph(a);
    graphs.second = build_mesh_graph(b);
    return graphs;
  }
  std::thread other([&] { graphs.second = build_mesh_graph(b); });
  graphs.first = build_mesh_graph(a);
  other.join();
  return graphs;
}

}  // namespace mvcs::core::matching
