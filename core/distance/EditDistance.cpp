#include "core/distance/EditDistance.h"

#include <algorithm>
#include <span>
#include <thread>

namespace mvcs::core::distance {
namespace {

using geometry::distance;

// One side's adjacency term: each adjacent pair costs 1/(v1+v2) when its partners are
// not adjacent (or not both matched), w/(v1+v2) when they are.
double adjacency_side(const MeshGraph& g, const MeshGraph& h, const std::vector<int32_t>& vmap,
                      const std::vector<int32_t>& fmap, bool faces_only) {
  double sum = 0;
  for (uint32_t f = 0; f < g.face_count(); ++f) {
    double fv = g.face_valence(f);
    int32_t pf = fmap[f];
    for (uint32_t n : g.neighbors_of_face(f)) {
      if (n < f) continue;
      double cost = 1;
      if (pf != kUnmatched && fmap[n] != kUnmatched &&
          sorted_contains(h.neighbors_of_face(static_cast<uint32_t>(pf)), static_cast<uint32_t>(fmap[n])))
        cost = adjacency_weight(distance(g.face_centroids[f], g.face_centroids[n]),
                                distance(h.face_centroids[pf], h.face_centroids[fmap[n]]));
      sum += cost / (fv + g.face_valence(n));
    }
    if (faces_only) continue;
    auto c = g.corners(f);
    for (size_t k = 0; k < c.size(); ++k) {
      bool repeat = false;
      for (size_t l = 0; l < k; ++l) repeat |= c[l] == c[k];
      if (repeat) continue;
      double cost = 1;
      int32_t pv = vmap[c[k]];
      if (pf != kUnmatched && pv != kUnmatched) {
        auto pc = h.corners(static_cast<uint32_t>(pf));
        if (std::find(pc.begin(), pc.end(), static_cast<uint32_t>(pv)) != pc.end())
          cost = adjacency_weight(distance(g.face_centroids[f], g.position(c[k])),
                                  distance(h.face_centroids[pf], h.position(static_cast<uint32_t>(pv))));
      }
      sum += cost / (fv + g.vertex_valence(c[k]));
    }
  }
  if (faces_only) return sum;
  for (uint32_t v = 0; v < g.vertex_count(); ++v)
    for (uint32_t n : g.neighbors_of_vertex(v)) {
      if (n < v) continue;
      double cost = 1;
      if (vmap[v] != kUnmatched && vmap[n] != kUnmatched &&
          sorted_contains(h.neighbors_of_vertex(static_cast<uint32_t>(vmap[v])), static_cast<uint32_t>(vmap[n])))
        cost = adjacency_weight(distance(g.position(v), g.position(n)),
                                distance(h.position(static_cast<uint32_t>(vmap[v])), h.position(static_cast<uint32_t>(vmap[n]))));
      sum += cost / (g.vertex_valence(v) + g.vertex_valence(n));
    }
  return sum;
}

}  // namespace

double unit_edge_scale(const MeshGraph& a, const MeshGraph& b) {
  double len = a.edge_length_sum + b.edge_length_sum;
  uint64_t count = a.edge_count + b.edge_count;
  double avg = count ? len / static_cast<double>(count) : 0;
  return (avg > 0 && std::isfinite(avg)) ? 1 / avg : 1;
}

EditCost edit_cost(const MeshGraph& a, const MeshGraph& b, const Correspondence& m, const EditDistanceOptions& o) {
  const double scale = o.scale > 0 ? o.scale : unit_edge_scale(a, b);
  EditCost c;
  for (int32_t x : m.face_a_to_b) c.unmatched += x == kUnmatched;
  for (int32_t x : m.face_b_to_a) c.unmatched += x == kUnmatched;
  if (!o.faces_only) {
    for (int32_t x : m.vertex_a_to_b) c.unmatched += x == kUnmatched;
    for (int32_t x : m.vertex_b_to_a) c.unmatched += x == kUnmatched;
  }
  for (uint32_t v = 0; !o.faces_only && v < a.vertex_count(); ++v) {
    int32_t w = m.vertex_a_to_b[v];
    if (w == kUnmatched) continue;
    c.geometric += position_term(distance(a.position(v), b.position(static_cast<uint32_t>(w))) * scale) +
                   normal_term(a.vertex_normals[v], b.vertex_normals[w], o.absolute_normals);
  }
  for (uint32_t f = 0; f < a.face_count(); ++f) {
    int32_t g = m.face_a_to_b[f];
    if (g == kUnmatched) continue;
    c.geometric += position_term(distance(a.face_centroids[f], b.face_centroids[g]) * scale) +
                   normal_term(a.face_normals[f], b.face_normals[g], o.absolute_normals);
  }
  double side_a = 0, side_b = 0;
  auto side = [&](bool of_a) {
    (of_a ? side_a : side_b) = of_a ? adjacency_side(a, b, m.vertex_a_to_b, m.face_a_to_b, o.faces_only)
                                    : adjacency_side(b, a, m.vertex_b_to_a, m.face_b_to_a, o.faces_only);
  };
  if (o.threads >= 2) {
    std::jthread other([&] { side(false); });  // joins on any exit
    side(true);
  } else {
    side(true);
    side(false);
  }
  c.adjacency = side_a + side_b;
  c.total = o.unmatched_weight * c.unmatched + o.geometric_weight * c.geometric + o.adjacency_weight * c.adjacency;
  return c;
}

}  // namespace mvcs::core::distance
