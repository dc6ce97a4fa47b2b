#include "core/matching/MeshMatching.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/matching/Matcher.h"
#include "core/spatial/PointIndex.h"

namespace mvcs::core::matching {
namespace detail {

Matcher::Matcher(const MeshGraph& a, const MeshGraph& b, const MatchOptions& o) : a_(a), b_(b), o_(o) {
  scale_ = distance::unit_edge_scale(a, b);
  va_.assign(a.vertex_count(), kUnmatched);
  vb_.assign(b.vertex_count(), kUnmatched);
  fa_.assign(a.face_count(), kUnmatched);
  fb_.assign(b.face_count(), kUnmatched);
  face_exact_.assign(a.face_count(), 0);
  vertex_exact_.assign(a.vertex_count(), 0);
}

Matching Matcher::run() {
  exact_faces();
  exact_vertices();
  components_ = connected_components(a_);
  if (o_.topology_seeds) topology_seeds();
  double wg = o_.geometric_weight, ratio = o_.backtrack_ratio;
  for (int it = 0; it < o_.iterations; ++it) {
    greedy(wg);
    if (it + 1 < o_.iterations) backtrack(ratio);
    wg *= o_.geometric_decay;
    ratio /= 2;
  }
  if (o_.final_free_pass) {
    free_pass_ = true;
    greedy(wg / o_.geometric_decay);
  }
  match_leftover_vertices();
  Matching m;
  m.vertex_a_to_b = std::move(va_);
  m.vertex_b_to_a = std::move(vb_);
  m.face_a_to_b = std::move(fa_);
  m.face_b_to_a = std::move(fb_);
  m.face_exact_a = std::move(face_exact_);
  m.scale = scale_;
  return m;
}

std::vector<uint32_t> Matcher::connected_components(const MeshGraph& g) {
  std::vector<uint32_t> comp(g.face_count(), UINT32_MAX);
  std::vector<uint32_t> stack;
  uint32_t next = 0;
  for (uint32_t f = 0; f < g.face_count(); ++f) {
    if (comp[f] != UINT32_MAX) continue;
    comp[f] = next;
    stack.push_back(f);
    while (!stack.empty()) {
      uint32_t x = stack.back();
      stack.pop_back();
      for (uint32_t y : g.neighbors_of_face(x))
        if (comp[y] == UINT32_MAX) {
          comp[y] = next;
          stack.push_back(y);
        }
    }
    ++next;
  }
  return comp;
}

void Matcher::backtrack(double ratio) {
  const uint32_t nf = a_.face_count();
  std::vector<uint32_t> comp_size;
  for (uint32_t c : components_) {
    if (c >= comp_size.size()) comp_size.resize(c + 1, 0);
    ++comp_size[c];
  }
  // Regions: matched faces joined where their adjacency is matched on both sides.
  std::vector<uint32_t> region(nf, UINT32_MAX);
  std::vector<uint32_t> region_size;
  std::vector<uint8_t> region_exact;
  std::vector<uint32_t> stack;
  for (uint32_t f = 0; f < nf; ++f) {
    if (fa_[f] == kUnmatched || region[f] != UINT32_MAX) continue;
    uint32_t id = static_cast<uint32_t>(region_size.size());
    region_size.push_back(0);
    region_exact.push_back(0);
    region[f] = id;
    stack.push_back(f);
    while (!stack.empty()) {
      uint32_t x = stack.back();
      stack.pop_back();
      ++region_size[id];
      region_exact[id] |= face_exact_[x];
      auto nb = b_.neighbors_of_face(static_cast<uint32_t>(fa_[x]));
      for (uint32_t y : a_.neighbors_of_face(x))
        if (region[y] == UINT32_MAX && fa_[y] != kUnmatched && sorted_contains(nb, static_cast<uint32_t>(fa_[y]))) {
          region[y] = id;
          stack.push_back(y);
        }
    }
  }
  bool changed = false;
  for (uint32_t f = 0; f < nf; ++f) {
    if (fa_[f] == kUnmatched) continue;
    uint32_t id = region[f];
    if (region_exact[id]) continue;
    if (static_cast<double>(region_size[id]) < ratio * comp_size[components_[f]]) {
      fb_[static_cast<uint32_t>(fa_[f])] = kUnmatched;
      fa_[f] = kUnmatched;
      changed = true;
    }
  }
  if (!changed) return;
  // A vertex keeps its partner while a matched face or the fast path vouches for it.
  std::vector<uint8_t> held(a_.vertex_count(), 0);
  for (uint32_t f = 0; f < nf; ++f)
    if (fa_[f] != kUnmatched)
      for (uint32_t u : a_.corners(f)) held[u] = 1;
  for (uint32_t u = 0; u < a_.vertex_count(); ++u)
    if (va_[u] != kUnmatched && !held[u] && !vertex_exact_[u]) {
      vb_[static_cast<uint32_t>(va_[u])] = kUnmatched;
      va_[u] = kUnmatched;
    }
}

void Matcher::match_leftover_vertices() {
  std::vector<uint32_t> free_b;
  std::vector<Vec3> points;
  for (uint32_t v = 0; v < b_.vertex_count(); ++v)
    if (vb_[v] == kUnmatched) {
      free_b.push_back(v);
      points.push_back(b_.position(v));
    }
  if (free_b.empty()) return;
  spatial::PointIndex index(std::move(points), free_b);
  // First, vertices that moved with a rigidly moved part although none of their faces
  // survived (an extruded cap's corner next to the rim): one of the part's
  // translations takes them exactly onto an unmatched vertex.
  for (uint32_t u = 0; u < a_.vertex_count(); ++u) {
    if (va_[u] != kUnmatched) continue;
    Vec3 p = a_.position(u);
    for (const Vec3& t : translations_) {
      auto hit = index.nearest({p[0] + t[0], p[1] + t[1], p[2] + t[2]}, 1);
      if (hit.empty() || hit[0].distance * scale_ > o_.translation_tolerance || vb_[hit[0].id] != kUnmatched) continue;
      va_[u] = static_cast<int32_t>(hit[0].id);
      vb_[hit[0].id] = static_cast<int32_t>(u);
      break;
    }
  }
  struct Pair {
    double cost;
    uint32_t u, w;
  };
  std::vector<Pair> pairs;
  for (uint32_t u = 0; u < a_.vertex_count(); ++u) {
    if (va_[u] != kUnmatched) continue;
    for (const auto& hit : index.nearest(a_.position(u), static_cast<size_t>(o_.knn))) {
      if (vb_[hit.id] != kUnmatched) continue;
      // Geometry alone: an edge kept to a matched neighbour is no evidence here, since
      // every face around the vertex changed (a side wall joins the rim to the new
      // cap's rim, not to the moved vertex).
      // Within a few average edges (an extrusion's height): further away, a deleted
      // vertex and an added one are unrelated (a delete here and a poke across the
      // mesh), however alike their normals.
      double d = hit.distance * scale_;
      if (!(d <= kLeftoverReach)) break;
      double cost = wg_ * (position_term(d) + normal_term(a_.vertex_normals[u], b_.vertex_normals[hit.id], o_.absolute_normals));
      if (cost < kUnmatchedCost) pairs.push_back({cost, u, hit.id});
    }
  }
  std::sort(pairs.begin(), pairs.end(), [](auto& x, auto& y) {
    return x.cost != y.cost ? x.cost < y.cost : x.u != y.u ? x.u < y.u : x.w < y.w;
  });
  for (auto& p : pairs)
    if (va_[p.u] == kUnmatched && vb_[p.w] == kUnmatched) {
      va_[p.u] = static_cast<int32_t>(p.w);
      vb_[p.w] = static_cast<int32_t>(p.u);
    }
}

void Matcher::remember_translation(uint32_t fa, uint32_t fb) {
  const Vec3 &p = a_.face_centroids[fa], &q = b_.face_centroids[fb];
  Vec3 t{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  for (const Vec3& known : translations_)
    if (distance(known, t) * scale_ <= o_.translation_tolerance) return;
  if (translations_.size() < 64) translations_.push_back(t);
}

}  // namespace detail

Matching match_graphs(const MeshGraph& a, const MeshGraph& b, const MatchOptions& options) {
  Matching m = detail::Matcher(a, b, options).run();
  m.cost = distance::edit_cost(a, b, m);
  return m;
}

Matching match_meshes(const Mesh& a, const Mesh& b, const MatchOptions& options) {
  auto [ga, gb] = build_mesh_graphs(a, b, options.threads);
  return match_graphs(ga, gb, options);
}

}  // namespace mvcs::core::matching
