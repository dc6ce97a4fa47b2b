// Step 1 of the matching: the fast path (core/matching/MeshMatching.h).
#include <algorithm>
#include <thread>

#include "core/matching/FaceKey.h"
#include "core/matching/Matcher.h"

namespace mvcs::core::matching::detail {


std::vector<uint32_t> Matcher::position_rotations(uint32_t fa, uint32_t fb, uint32_t hint) const {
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

void Matcher::exact_faces() {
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

void Matcher::exact_vertices() {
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

}  // namespace mvcs::core::matching::detail

namespace mvcs::core::matching {

std::vector<uint64_t> face_position_hashes(const MeshGraph& g) {
  std::vector<uint64_t> out(g.face_count());
  for (uint32_t f = 0; f < g.face_count(); ++f) out[f] = detail::face_key(g, f).hash;
  return out;
}

}  // namespace mvcs::core::matching
