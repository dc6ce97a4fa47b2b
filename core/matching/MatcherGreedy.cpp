// Step 2 of the matching: the greedy step and its seeds (core/matching/MeshMatching.h).
#include <algorithm>
#include <cmath>
#include <thread>
#include <unordered_map>

#include "core/matching/FaceKey.h"
#include "core/matching/Matcher.h"
#include "core/spatial/PointIndex.h"

namespace mvcs::core::matching::detail {

bool Matcher::consistent(uint32_t fa, uint32_t fb, uint32_t rot) const {
  auto ca = a_.corners(fa), cb = b_.corners(fb);
  const size_t n = ca.size();
  if (cb.size() != n || fa_[fa] != kUnmatched || fb_[fb] != kUnmatched) return false;
  for (size_t k = 0; k < n; ++k) {
    uint32_t u = ca[k], w = cb[(k + rot) % n];
    if (va_[u] == static_cast<int32_t>(w)) continue;
    if (va_[u] != kUnmatched || vb_[w] != kUnmatched) return false;
    // A vertex repeated within a face must map to one vertex repeated the same way.
    for (size_t l = 0; l < k; ++l)
      if ((ca[l] == u) != (cb[(l + rot) % n] == w)) return false;
  }
  return true;
}

std::optional<double> Matcher::evaluate(uint32_t fa, uint32_t fb, uint32_t rot, double wg) const {
  if (!consistent(fa, fb, rot)) return std::nullopt;
  double nt = normal_term(a_.face_normals[fa], b_.face_normals[fb], o_.absolute_normals);
  double face_geom = position_term(distance(a_.face_centroids[fa], b_.face_centroids[fb]) * scale_) + nt;
  auto ca = a_.corners(fa), cb = b_.corners(fb);
  const size_t n = ca.size();
  const double fval_a = a_.face_valence(fa), fval_b = b_.face_valence(fb);
  double corner_geom = 0, reward = 0;
  int fresh = 0;
  for (size_t k = 0; k < n; ++k) {
    uint32_t u = ca[k], w = cb[(k + rot) % n];
    if (va_[u] == static_cast<int32_t>(w)) {
      // Face-vertex adjacency kept on both sides.
      reward += 1 / (fval_a + a_.vertex_valence(u)) + 1 / (fval_b + b_.vertex_valence(w));
    } else {
      bool repeat = false;
      for (size_t l = 0; l < k; ++l) repeat |= ca[l] == u;
      if (repeat) continue;
      ++fresh;
      corner_geom += position_term(distance(a_.position(u), b_.position(w)) * scale_) +
                     normal_term(a_.vertex_normals[u], b_.vertex_normals[w], o_.absolute_normals);
    }
  }
  auto nb = b_.neighbors_of_face(fb);
  int support = 0;
  double neighbor_turn = 0;
  for (uint32_t ga : a_.neighbors_of_face(fa)) {
    int32_t gb = fa_[ga];
    if (gb == kUnmatched || !sorted_contains(nb, static_cast<uint32_t>(gb))) continue;
    ++support;
    neighbor_turn = std::max(neighbor_turn, normal_term(a_.face_normals[ga], b_.face_normals[gb], o_.absolute_normals));
    double da = distance(a_.face_centroids[fa], a_.face_centroids[ga]);
    double db = distance(b_.face_centroids[fb], b_.face_centroids[gb]);
    double w = adjacency_weight(da, db);
    reward += (1 - w) / (fval_a + a_.face_valence(ga)) + (1 - w) / (fval_b + b_.face_valence(gb));
  }
  if (!free_pass_ && fresh >= 2 && support > 0 && nt - neighbor_turn > o_.max_turn) return std::nullopt;
  // Matching the pair and its fresh corners saves two unmatched elements each.
  const double unmatched = 2 * kUnmatchedCost * (1 + fresh);
  double delta = -unmatched + wg * (face_geom + corner_geom) - reward;
  if (!(delta < 0)) return std::nullopt;
  // Adjacency first: a pair held by more kept edge adjacencies always goes before one
  // held by fewer, so growth follows the connectivity even where the geometric term
  // saturates (a sculpt that moved vertices by many edge lengths).
  return wg * (face_geom + (fresh ? corner_geom / fresh : 0)) - reward - kSupportTier * support;
}

double Matcher::shape_change(uint32_t fa, uint32_t fb, uint32_t rot) const {
  auto ca = a_.corners(fa), cb = b_.corners(fb);
  const size_t n = ca.size();
  const Vec3 &oa = a_.face_centroids[fa], &ob = b_.face_centroids[fb];
  double largest = 0, perimeter = 0;
  for (size_t k = 0; k < n; ++k) {
    Vec3 p = a_.position(ca[k]), q = b_.position(cb[(k + rot) % n]);
    Vec3 rel{(p[0] - oa[0]) - (q[0] - ob[0]), (p[1] - oa[1]) - (q[1] - ob[1]), (p[2] - oa[2]) - (q[2] - ob[2])};
    largest = std::max(largest, distance(rel, {0, 0, 0}));
    perimeter += distance(p, a_.position(ca[(k + 1) % n]));
  }
  if (!(perimeter > 0)) return largest > 0 ? INFINITY : 0;
  return largest / (perimeter / static_cast<double>(n));
}

void Matcher::assign(uint32_t fa, uint32_t fb, uint32_t rot, CandidateHeap* grow) {
  auto ca = a_.corners(fa), cb = b_.corners(fb);
  const size_t n = ca.size();
  fa_[fa] = static_cast<int32_t>(fb);
  fb_[fb] = static_cast<int32_t>(fa);
  for (size_t k = 0; k < n; ++k) {
    uint32_t u = ca[k], w = cb[(k + rot) % n];
    va_[u] = static_cast<int32_t>(w);
    vb_[w] = static_cast<int32_t>(u);
  }
  if (!grow) return;
  for (uint32_t u : ca)
    for (uint32_t g : a_.faces_of(u))
      if (fa_[g] == kUnmatched) push_candidates(g, *grow);
}

void Matcher::push_candidates(uint32_t fa, CandidateHeap& heap) const {
  auto ca = a_.corners(fa);
  const uint32_t n = static_cast<uint32_t>(ca.size());
  for (uint32_t k = 0; k < n; ++k) {
    int32_t w = va_[ca[k]];
    if (w == kUnmatched) continue;
    for (uint32_t fb : b_.faces_of(static_cast<uint32_t>(w))) {
      if (fb_[fb] != kUnmatched) continue;
      auto cb = b_.corners(fb);
      if (cb.size() != n) continue;
      for (uint32_t j = 0; j < n; ++j) {
        if (cb[j] != static_cast<uint32_t>(w)) continue;
        uint32_t rot = (j + n - k) % n;
        if (auto p = evaluate(fa, fb, rot, wg_)) heap.push({*p, fa, fb, rot});
      }
    }
  }
}

void Matcher::drain(CandidateHeap& heap, CandidateHeap& grow, bool anchors) {
  while (!heap.empty()) {
    Candidate c = heap.top();
    heap.pop();
    auto p = evaluate(c.fa, c.fb, c.rot, wg_);
    if (!p) continue;
    if (!anchors && *p > c.priority + 1e-12) {
      heap.push({*p, c.fa, c.fb, c.rot});
      continue;
    }
    assign(c.fa, c.fb, c.rot, &grow);
    if (anchors) {
      face_exact_[c.fa] = 1;
      remember_translation(c.fa, c.fb);
    }
    if (&heap != &grow) drain(grow, grow);
  }
}

std::vector<Candidate> Matcher::seeds() const {
  std::vector<uint32_t> free_a, free_b;
  for (uint32_t f = 0; f < a_.face_count(); ++f)
    if (fa_[f] == kUnmatched) free_a.push_back(f);
  for (uint32_t f = 0; f < b_.face_count(); ++f)
    if (fb_[f] == kUnmatched) free_b.push_back(f);
  if (free_a.empty() || free_b.empty()) return {};
  std::vector<Vec3> points;
  points.reserve(free_b.size());
  for (uint32_t f : free_b) points.push_back(b_.face_centroids[f]);
  spatial::PointIndex index(std::move(points), free_b);
  unsigned threads = std::max(1u, std::min(o_.threads, static_cast<unsigned>(free_a.size() / 256 + 1)));
  std::vector<std::vector<Candidate>> parts(threads);
  auto work = [&](unsigned t) {
    for (size_t i = t; i < free_a.size(); i += threads) {
      uint32_t fa = free_a[i];
      const uint32_t n = a_.mesh->face_size(fa);
      std::optional<Candidate> best;
      for (const auto& hit : index.nearest(a_.face_centroids[fa], static_cast<size_t>(o_.knn))) {
        if (b_.mesh->face_size(hit.id) != n) continue;
        if (!free_pass_ && normal_term(a_.face_normals[fa], b_.face_normals[hit.id], o_.absolute_normals) > o_.max_seed_normal_term)
          continue;
        for (uint32_t rot = 0; rot < n; ++rot) {
          auto p = evaluate(fa, hit.id, rot, wg_);
          if (!p) continue;
          Candidate c{*p, fa, hit.id, rot};
          if (!best || *best > c) best = c;
        }
      }
      if (best) parts[t].push_back(*best);
    }
  };
  {
    std::vector<std::jthread> pool;  // joined on scope exit, also when work(0) throws
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, t);
    work(0);
  }
  std::vector<Candidate> all;
  for (auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  return all;
}

std::vector<Candidate> Matcher::translated_seeds() const {
  const double quantum = o_.translation_tolerance / scale_;
  std::unordered_map<uint64_t, std::vector<FaceKey>> shapes;
  for (uint32_t f = 0; f < b_.face_count(); ++f)
    if (fb_[f] == kUnmatched && b_.mesh->face_size(f) > 0) {
      FaceKey k = shape_key(b_, f, quantum);
      shapes[k.hash].push_back(k);
    }
  struct Found {
    uint32_t fa, fb, rot;
    double distance;
    uint64_t translation;
  };
  std::vector<Found> found;
  if (shapes.empty()) return {};
  const double vote_quantum = 1e-4 / scale_;
  for (uint32_t fa = 0; fa < a_.face_count(); ++fa) {
    if (fa_[fa] != kUnmatched || a_.mesh->face_size(fa) == 0) continue;
    FaceKey ka = shape_key(a_, fa, quantum);
    auto it = shapes.find(ka.hash);
    if (it == shapes.end()) continue;
    const uint32_t n = a_.mesh->face_size(fa);
    // A regular grid makes many faces congruent: only the nearest are worth costing.
    std::vector<const FaceKey*> nearest;
    for (const FaceKey& kb : it->second) nearest.push_back(&kb);
    auto dist = [&](const FaceKey* k) { return distance(a_.face_centroids[fa], b_.face_centroids[k->face]); };
    if (nearest.size() > static_cast<size_t>(o_.knn)) {
      std::partial_sort(nearest.begin(), nearest.begin() + o_.knn, nearest.end(), [&](auto* x, auto* y) {
        double dx = dist(x), dy = dist(y);
        return dx != dy ? dx < dy : x->face < y->face;
      });
      nearest.resize(static_cast<size_t>(o_.knn));
    }
    for (const FaceKey* kb : nearest) {
      if (b_.mesh->face_size(kb->face) != n) continue;
      if (normal_term(a_.face_normals[fa], b_.face_normals[kb->face], o_.absolute_normals) > o_.translation_tolerance) continue;
      uint32_t rot = (kb->start + n - ka.start) % n;
      if (shape_change(fa, kb->face, rot) > o_.translation_tolerance) continue;
      if (!evaluate(fa, kb->face, rot, wg_)) continue;
      const Vec3 &p = a_.face_centroids[fa], &q = b_.face_centroids[kb->face];
      auto cell = [&](double x) { return static_cast<uint64_t>(std::llround(x / vote_quantum)); };
      uint64_t t = mix(mix(mix(0, cell(q[0] - p[0])), cell(q[1] - p[1])), cell(q[2] - p[2]));
      found.push_back({fa, kb->face, rot, dist(kb), t});
    }
  }
  // A part moved as one: its faces share one translation. Congruent neighbours (the
  // corner triangles of a midpoint subdivision are translates of each other) offer
  // other translations, each backed by few faces, so the most shared one wins.
  std::unordered_map<uint64_t, uint32_t> votes;
  for (const auto& f : found) ++votes[f.translation];
  std::vector<Candidate> out;
  for (size_t i = 0; i < found.size();) {
    size_t j = i;
    std::optional<Candidate> best;
    for (; j < found.size() && found[j].fa == found[i].fa; ++j) {
      // More votes first, then the shorter move; the distance term stays below 1.
      double priority = -static_cast<double>(votes[found[j].translation]) + position_term(found[j].distance);
      Candidate c{priority, found[j].fa, found[j].fb, found[j].rot};
      if (!best || *best > c) best = c;
    }
    out.push_back(*best);
    i = j;
  }
  return out;
}

void Matcher::greedy(double wg) {
  wg_ = wg;
  CandidateHeap grow;
  {
    CandidateHeap moved(std::greater<Candidate>{}, translated_seeds());
    drain(moved, grow, true);
  }
  for (uint32_t f = 0; f < a_.face_count(); ++f)
    if (fa_[f] == kUnmatched) push_candidates(f, grow);
  drain(grow, grow);
  // New seeds only where adjacency could not reach; each seed's region is grown
  // before the next seed is tried.
  for (int round = 0; round < 4; ++round) {
    auto s = seeds();
    if (s.empty()) break;
    CandidateHeap seed_heap(std::greater<Candidate>{}, std::move(s));
    size_t before = matched_faces();
    drain(seed_heap, grow);
    if (matched_faces() == before) break;
  }
}

size_t Matcher::matched_faces() const {
  return static_cast<size_t>(std::count_if(fa_.begin(), fa_.end(), [](int32_t x) { return x != kUnmatched; }));
}

}  // namespace mvcs::core::matching::detail
