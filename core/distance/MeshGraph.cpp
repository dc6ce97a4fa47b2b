#include "core/distance/MeshGraph.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/geometry/Polygon.h"

namespace mvcs::core::distance {
namespace {

// CSR from (key, value) pairs, each key's values sorted and unique. Keys are dense, so
// a counting sort places the pairs in linear time; only each key's short list is sorted.
void build_csr(const std::vector<std::pair<uint32_t, uint32_t>>& pairs, uint32_t keys,
               std::vector<uint32_t>& offsets, std::vector<uint32_t>& values) {
  std::vector<uint32_t> start(keys + 1, 0);
  for (const auto& [k, v] : pairs) ++start[k + 1];
  for (uint32_t i = 0; i < keys; ++i) start[i + 1] += start[i];
  values.resize(pairs.size());
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& [k, v] : pairs) values[fill[k]++] = v;
  }
  offsets.assign(keys + 1, 0);
  uint32_t out = 0;
  for (uint32_t k = 0; k < keys; ++k) {
    auto first = values.begin() + start[k], last = values.begin() + start[k + 1];
    std::sort(first, last);
    last = std::unique(first, last);
    out = static_cast<uint32_t>(std::copy(first, last, values.begin() + out) - values.begin());
    offsets[k + 1] = out;
  }
  values.resize(out);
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
    build_csr(vf, nv, g.vertex_face_offsets, g.vertex_faces);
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
    for (size_t k = 0; k < c.size(); ++k) {
      uint32_t a = c[k], b = c[(k + 1) % c.size()];
      if (a == b) continue;
      edges.push_back({std::min(a, b), std::max(a, b), f});
      vv.emplace_back(a, b);
      vv.emplace_back(b, a);
      double len = geometry::distance(g.position(a), g.position(b));
      if (std::isfinite(len)) {
        g.edge_length_sum += len;
        ++g.edge_count;
      }
    }
    g.face_centroids[f] = geometry::centroid(mesh, f);
    g.face_normals[f] = geometry::normalized(geometry::newell_normal(mesh, f));
  }
  build_csr(vv, nv, g.vertex_neighbor_offsets, g.vertex_neighbors);

  // Faces of each undirected edge: bucket the edges by their lower vertex (linear), then
  // sort each short bucket by (upper vertex, face).
  std::vector<uint32_t> bucket(nv + 1, 0);
  for (const auto& e : edges) ++bucket[e.lo + 1];
  for (uint32_t v = 0; v < nv; ++v) bucket[v + 1] += bucket[v];
  std::vector<EdgeFace> by_lo(edges.size());
  {
    std::vector<uint32_t> fill(bucket.begin(), bucket.end() - 1);
    for (const auto& e : edges) by_lo[fill[e.lo]++] = e;
  }
  edges.clear();
  edges.shrink_to_fit();
  std::vector<std::pair<uint32_t, uint32_t>> ff;
  for (uint32_t v = 0; v < nv; ++v) {
    auto first = by_lo.begin() + bucket[v], last = by_lo.begin() + bucket[v + 1];
    std::sort(first, last);
    for (auto i = first; i != last;) {
      auto j = i;
      while (j != last && j->hi == i->hi) ++j;
      for (auto x = i; x != j; ++x)
        for (auto y = i; y != j; ++y)
          if (x->face != y->face) ff.emplace_back(x->face, y->face);
      i = j;
    }
  }
  build_csr(ff, nf, g.face_neighbor_offsets, g.face_neighbors);

  g.vertex_normals.resize(nv);
  for (uint32_t v = 0; v < nv; ++v) {
    Vec3 n{0, 0, 0};
    for (uint32_t f : g.faces_of(v))
      for (int i = 0; i < 3; ++i) n[i] += g.face_normals[f][i];
    g.vertex_normals[v] = geometry::normalized(n);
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
  {
    std::jthread other([&] { graphs.second = build_mesh_graph(b); });  // joins on any exit
    graphs.first = build_mesh_graph(a);
  }
  return graphs;
}

}  // namespace mvcs::core::distance
