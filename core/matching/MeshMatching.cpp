#include "core/matching/MeshMatching.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <optional>
#include <queue>
#include <thread>
#include <unordered_map>

#include "core/spatial/PointIndex.h"

namespace mvcs::core::matching {
namespace {

using distance::adjacency_weight;
using distance::kUnmatchedCost;
using distance::normal_term;
using distance::position_term;
using distance::sorted_contains;
using geometry::distance;

// Bits of a vertex position: the fast path's identity, so -0.0 and 0.0 differ and NaNs
// with equal payloads are equal, exactly as the stored mesh keeps them.
struct PositionBits {
  uint64_t x, y, z;
  auto operator<=>(const PositionBits&) const = default;
};
PositionBits position_bits(const MeshGraph& g, uint32_t v) {
  const double* p = g.mesh->positions.data() + 3 * v;
  return {std::bit_cast<uint64_t>(p[0]), std::bit_cast<uint64_t>(p[1]), std::bit_cast<uint64_t>(p[2])};
}

uint64_t mix(uint64_t h, uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h *= 0xff51afd7ed558ccdULL;
  return h ^ (h >> 33);
}

// A face as a cycle of per-corner triples (positions, or offsets from the centroid): the
// rotation whose sequence is lexicographically smallest, and a hash of that sequence.
struct FaceKey {
  uint64_t hash;
  uint32_t face;
  uint32_t start;
};

template <class CornerBits>
FaceKey cyclic_key(size_t n, uint32_t face, const CornerBits& bits) {
  uint32_t start = 0;
  auto less_from = [&](size_t s, size_t t) {
    for (size_t k = 0; k < n; ++k) {
      auto ps = bits((s + k) % n), pt = bits((t + k) % n);
      if (ps != pt) return ps < pt;
    }
    return false;
  };
  for (size_t s = 1; s < n; ++s)
    if (less_from(s, start)) start = static_cast<uint32_t>(s);
  uint64_t h = mix(0x243f6a8885a308d3ULL, n);
  for (size_t k = 0; k < n; ++k) {
    auto p = bits((start + k) % n);
    h = mix(mix(mix(h, p.x), p.y), p.z);
  }
  return {h, face, start};
}

FaceKey face_key(const MeshGraph& g, uint32_t f) {
  auto c = g.corners(f);
  return cyclic_key(c.size(), f, [&](size_t k) { return position_bits(g, c[k]); });
}

// The face's shape up to translation: corner offsets from the centroid, rounded to
// `quantum`. Rigidly translated copies share it (but for rounding at a cell border).
FaceKey shape_key(const MeshGraph& g, uint32_t f, double quantum) {
  auto c = g.corners(f);
  const Vec3& o = g.face_centroids[f];
  auto cell = [&](double x) { return std::bit_cast<uint64_t>(static_cast<int64_t>(std::llround(x / quantum))); };
  return cyclic_key(c.size(), f, [&](size_t k) {
    Vec3 p = g.position(c[k]);
    return PositionBits{cell(p[0] - o[0]), cell(p[1] - o[1]), cell(p[2] - o[2])};
  });
}

// Runs fa(), fb() on two threads when allowed; both finish before it returns.
template <class A, class B>
void run_pair(unsigned threads, A&& fa, B&& fb) {
  if (threads < 2) {
    fa();
    fb();
    return;
  }
  std::jthread t(std::forward<B>(fb));  // joins even when fa() throws
  fa();
}

struct Candidate {
  double priority;
  uint32_t fa, fb, rot;
  bool operator>(const Candidate& o) const {
    if (priority != o.priority) return priority > o.priority;
    if (fa != o.fa) return fa > o.fa;
    if (fb != o.fb) return fb > o.fb;
    return rot > o.rot;
  }
};
// Priority step per kept edge adjacency; larger than any spread of the thesis's costs.
constexpr double kSupportTier = 16;

// How far (in average edges) a vertex whose faces all changed may have moved.
constexpr double kLeftoverReach = 3;

using CandidateHeap = std::priority_queue<Candidate, std::vector<Candidate>, std::greater<Candidate>>;

class Matcher {
 public:
  Matcher(const MeshGraph& a, const MeshGraph& b, const MatchOptions& o) : a_(a), b_(b), o_(o) {
    scale_ = distance::unit_edge_scale(a, b);
    va_.assign(a.vertex_count(), kUnmatched);
    vb_.assign(b.vertex_count(), kUnmatched);
    fa_.assign(a.face_count(), kUnmatched);
    fb_.assign(b.face_count(), kUnmatched);
    face_exact_.assign(a.face_count(), 0);
    vertex_exact_.assign(a.vertex_count(), 0);
  }

  Matching run() {
    exact_faces();
    exact_vertices();
    components_ = connected_components(a_);
    double wg = o_.geometric_weight, ratio = o_.backtrack_ratio;
    for (int it = 0; it < o_.iterations; ++it) {
      greedy(wg);
      if (it + 1 < o_.iterations) backtrack(ratio);
      wg *= o_.geometric_decay;
      ratio /= 2;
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

 private:
  // ---- fast path -------------------------------------------------------------------

  // Rotations r with position(a corner k) == position(b corner k + r) for every k.
  std::vector<uint32_t> position_rotations(uint32_t fa, uint32_t fb, uint32_t hint) const {
    auto ca = a_.corners(fa), cb = b_.corners(fb);
    const size_t n = ca.size();
    std::vector<uint32_t> rots;
    if (cb.size() != n) return rots;
    for (size_t i = 0; i < n; ++i) {
      uint32_t r = static_cast<uint32_t>((hint + i) % n);
      bool same = true;
      for (size_t k = 0; k < n && same; ++k) same = position_bits(a_, ca[k]) == position_bits(b_, cb[(k + r) % n]);
      if (same) rots.push_back(r);
    }
    return rots;
  }

  void exact_faces() {
    std::vector<FaceKey> ka(a_.face_count()), kb(b_.face_count());
    run_pair(
        o_.threads,
        [&] {
          for (uint32_t f = 0; f < a_.face_count(); ++f) ka[f] = face_key(a_, f);
          std::sort(ka.begin(), ka.end(), [](auto& x, auto& y) { return x.hash != y.hash ? x.hash < y.hash : x.face < y.face; });
        },
        [&] {
          for (uint32_t f = 0; f < b_.face_count(); ++f) kb[f] = face_key(b_, f);
          std::sort(kb.begin(), kb.end(), [](auto& x, auto& y) { return x.hash != y.hash ? x.hash < y.hash : x.face < y.face; });
        });
    struct Group {
      size_t a0, a1, b0, b1;
    };
    std::vector<Group> groups;
    for (size_t i = 0, j = 0; i < ka.size() && j < kb.size();) {
      if (ka[i].hash < kb[j].hash) { ++i; continue; }
      if (kb[j].hash < ka[i].hash) { ++j; continue; }
      size_t i1 = i, j1 = j;
      while (i1 < ka.size() && ka[i1].hash == ka[i].hash) ++i1;
      while (j1 < kb.size() && kb[j1].hash == kb[j].hash) ++j1;
      groups.push_back({i, i1, j, j1});
      i = i1;
      j = j1;
    }
    // Unique pairs first: they fix the vertices that ambiguous groups then agree with.
    for (const Group& g : groups) {
      if (g.a1 - g.a0 != 1 || g.b1 - g.b0 != 1) continue;
      const FaceKey &x = ka[g.a0], &y = kb[g.b0];
      uint32_t n = a_.mesh->face_size(x.face);
      uint32_t hint = (y.start + n - x.start) % std::max<uint32_t>(n, 1);
      for (uint32_t r : position_rotations(x.face, y.face, hint))
        if (consistent(x.face, y.face, r)) {
          assign(x.face, y.face, r, nullptr);
          face_exact_[x.face] = 1;
          break;
        }
    }
    for (const Group& g : groups) {
      if (g.a1 - g.a0 == 1 && g.b1 - g.b0 == 1) continue;
      for (size_t i = g.a0; i < g.a1; ++i) {
        uint32_t f = ka[i].face;
        int best_score = -1;
        uint32_t best_fb = 0, best_r = 0;
        for (size_t j = g.b0; j < g.b1; ++j) {
          uint32_t h = kb[j].face;
          if (fb_[h] != kUnmatched) continue;
          for (uint32_t r : position_rotations(f, h, 0)) {
            if (!consistent(f, h, r)) continue;
            int score = 0;
            auto ca = a_.corners(f);
            for (size_t k = 0; k < ca.size(); ++k) score += va_[ca[k]] != kUnmatched;
            if (score > best_score) {
              best_score = score;
              best_fb = h;
              best_r = r;
            }
          }
        }
        if (best_score >= 0) {
          assign(f, best_fb, best_r, nullptr);
          face_exact_[f] = 1;
        }
      }
    }
    for (uint32_t v = 0; v < a_.vertex_count(); ++v) vertex_exact_[v] = va_[v] != kUnmatched;
  }

  // Vertices no matched face placed, matched by bit-identical position; among twins at
  // one position the one whose neighbours' partners are its partner's neighbours wins.
  void exact_vertices() {
    struct Key {
      PositionBits p;
      uint32_t v;
      bool operator<(const Key& o) const { return p != o.p ? p < o.p : v < o.v; }
    };
    std::vector<Key> ka, kb;
    for (uint32_t v = 0; v < a_.vertex_count(); ++v)
      if (va_[v] == kUnmatched) ka.push_back({position_bits(a_, v), v});
    for (uint32_t v = 0; v < b_.vertex_count(); ++v)
      if (vb_[v] == kUnmatched) kb.push_back({position_bits(b_, v), v});
    std::sort(ka.begin(), ka.end());
    std::sort(kb.begin(), kb.end());
    for (size_t i = 0, j = 0; i < ka.size() && j < kb.size();) {
      if (ka[i].p < kb[j].p) { ++i; continue; }
      if (kb[j].p < ka[i].p) { ++j; continue; }
      size_t i1 = i, j1 = j;
      while (i1 < ka.size() && ka[i1].p == ka[i].p) ++i1;
      while (j1 < kb.size() && kb[j1].p == kb[j].p) ++j1;
      struct Pair {
        int score;
        uint32_t u, w;
      };
      std::vector<Pair> pairs;
      for (size_t x = i; x < i1; ++x)
        for (size_t y = j; y < j1; ++y) {
          int score = 0;
          auto nb = b_.neighbors_of_vertex(kb[y].v);
          for (uint32_t n : a_.neighbors_of_vertex(ka[x].v))
            if (va_[n] != kUnmatched && sorted_contains(nb, static_cast<uint32_t>(va_[n]))) ++score;
          pairs.push_back({score, ka[x].v, kb[y].v});
        }
      std::stable_sort(pairs.begin(), pairs.end(), [](auto& p, auto& q) { return p.score > q.score; });
      for (auto& p : pairs)
        if (va_[p.u] == kUnmatched && vb_[p.w] == kUnmatched) {
          va_[p.u] = static_cast<int32_t>(p.w);
          vb_[p.w] = static_cast<int32_t>(p.u);
          vertex_exact_[p.u] = 1;
        }
      i = i1;
      j = j1;
    }
  }

  // ---- greedy step ------------------------------------------------------------------

  // Whether matching fa to fb, with a corner k going to b corner k + rot, keeps every
  // vertex match one-to-one.
  bool consistent(uint32_t fa, uint32_t fb, uint32_t rot) const {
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

  // The greedy's priority for a consistent pair (lower is better), or nullopt when the
  // pair is not allowed or would not lower the edit distance.
  std::optional<double> evaluate(uint32_t fa, uint32_t fb, uint32_t rot, double wg) const {
    if (!consistent(fa, fb, rot)) return std::nullopt;
    double nt = normal_term(a_.face_normals[fa], b_.face_normals[fb]);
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
                       normal_term(a_.vertex_normals[u], b_.vertex_normals[w]);
      }
    }
    auto nb = b_.neighbors_of_face(fb);
    int support = 0;
    double neighbor_turn = 0;
    for (uint32_t ga : a_.neighbors_of_face(fa)) {
      int32_t gb = fa_[ga];
      if (gb == kUnmatched || !sorted_contains(nb, static_cast<uint32_t>(gb))) continue;
      ++support;
      neighbor_turn = std::max(neighbor_turn, normal_term(a_.face_normals[ga], b_.face_normals[gb]));
      double da = distance(a_.face_centroids[fa], a_.face_centroids[ga]);
      double db = distance(b_.face_centroids[fb], b_.face_centroids[gb]);
      double w = adjacency_weight(da, db);
      reward += (1 - w) / (fval_a + a_.face_valence(ga)) + (1 - w) / (fval_b + b_.face_valence(gb));
    }
    if (fresh >= 2 && support > 0 && nt - neighbor_turn > o_.max_turn) return std::nullopt;
    // Matching the pair and its fresh corners saves two unmatched elements each.
    const double unmatched = 2 * kUnmatchedCost * (1 + fresh);
    double delta = -unmatched + wg * (face_geom + corner_geom) - reward;
    if (!(delta < 0)) return std::nullopt;
    // Adjacency first: a pair held by more kept edge adjacencies always goes before one
    // held by fewer, so growth follows the connectivity even where the geometric term
    // saturates (a sculpt that moved vertices by many edge lengths).
    return wg * (face_geom + (fresh ? corner_geom / fresh : 0)) - reward - kSupportTier * support;
  }

  // The largest move of a corner relative to the face's centroid, over the face's mean
  // edge length.
  double shape_change(uint32_t fa, uint32_t fb, uint32_t rot) const {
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

  void assign(uint32_t fa, uint32_t fb, uint32_t rot, CandidateHeap* grow) {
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

  // Pairs for the unmatched face fa that agree with one of its matched corners.
  void push_candidates(uint32_t fa, CandidateHeap& heap) const {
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

  // Pops candidates best first, re-costing each (neighbours matched since it was pushed
  // change its cost) and accepting it when its current cost is still the best.
  // Rigid-move seeds (`anchors`) keep their own ranking, most shared translation first, and
  // are as certain as the fast path: backtracking never undoes them.
  void drain(CandidateHeap& heap, CandidateHeap& grow, bool anchors = false) {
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

  // Seeds: for each unmatched face, its best pair among the knn nearest unmatched faces
  // of the other mesh. Costed in parallel, merged in face order.
  std::vector<Candidate> seeds() const {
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
          if (normal_term(a_.face_normals[fa], b_.face_normals[hit.id]) > o_.max_seed_normal_term) continue;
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

  // Seeds for rigid moves: pairs of unmatched faces with the same shape up to
  // translation (found by hashing, not searching), the most shared translation first.
  std::vector<Candidate> translated_seeds() const {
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
        if (normal_term(a_.face_normals[fa], b_.face_normals[kb->face]) > o_.translation_tolerance) continue;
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

  void greedy(double wg) {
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

  size_t matched_faces() const {
    return static_cast<size_t>(std::count_if(fa_.begin(), fa_.end(), [](int32_t x) { return x != kUnmatched; }));
  }

  // ---- backtracking -----------------------------------------------------------------

  static std::vector<uint32_t> connected_components(const MeshGraph& g) {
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

  void backtrack(double ratio) {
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

  // ---- leftovers --------------------------------------------------------------------

  // Vertices no face match placed, paired after the greedy step: first by a rigidly
  // moved part's translation, then the cheapest of the knn nearest within
  // kLeftoverReach when that saves at least half of the pair's unmatched cost.
  void match_leftover_vertices() {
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
        double cost = wg_ * (position_term(d) + normal_term(a_.vertex_normals[u], b_.vertex_normals[hit.id]));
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

  // The distinct translations of rigid-move seeds (few: one per moved part).
  void remember_translation(uint32_t fa, uint32_t fb) {
    const Vec3 &p = a_.face_centroids[fa], &q = b_.face_centroids[fb];
    Vec3 t{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    for (const Vec3& known : translations_)
      if (distance(known, t) * scale_ <= o_.translation_tolerance) return;
    if (translations_.size() < 64) translations_.push_back(t);
  }

  const MeshGraph& a_;
  const MeshGraph& b_;
  const MatchOptions& o_;
  double scale_ = 1;
  double wg_ = 1;
  std::vector<int32_t> va_, vb_, fa_, fb_;
  std::vector<uint8_t> face_exact_, vertex_exact_;
  std::vector<uint32_t> components_;
  std::vector<Vec3> translations_;
};

}  // namespace

Matching match_graphs(const MeshGraph& a, const MeshGraph& b, const MatchOptions& options) {
  Matching m = Matcher(a, b, options).run();
  m.cost = distance::edit_cost(a, b, m);
  return m;
}

Matching match_meshes(const Mesh& a, const Mesh& b, const MatchOptions& options) {
  auto [ga, gb] = build_mesh_graphs(a, b, options.threads);
  return match_graphs(ga, gb, options);
}

}  // namespace mvcs::core::matching
