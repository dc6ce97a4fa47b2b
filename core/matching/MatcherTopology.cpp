// Step 1b of the matching: topology seeds (core/matching/MeshMatching.h).
#include <algorithm>
#include <cmath>

#include "core/matching/ColourRefinement.h"
#include "core/matching/Matcher.h"

namespace mvcs::core::matching::detail {

namespace {

// A colour class larger than this (a regular grid's interior) names no face.
constexpr size_t kMaxClass = 64;
// Only between mirror twins is the nearest candidate a guess worth making: in a larger
// class (a surface of revolution, a UV sphere) a neighbour one step round is as near.
constexpr size_t kMaxTwins = 2;

struct Seed {
  double ambiguity;  // nearest candidate's centroid distance over the second's (0: the only one)
  uint32_t fa, fb, rot;
  bool operator<(const Seed& o) const { return ambiguity != o.ambiguity ? ambiguity < o.ambiguity : fa < o.fa; }
};

}  // namespace

void Matcher::topology_seeds() {
  // Only where the fast path left faces: a diff of an unchanged mesh pays nothing.
  if (std::none_of(fa_.begin(), fa_.end(), [](int32_t x) { return x == kUnmatched; })) return;
  std::vector<uint64_t> ca, cb;
  run_pair(
      o_.threads, [&] { ca = refine_colours(a_, o_.colour_rounds); }, [&] { cb = refine_colours(b_, o_.colour_rounds); });
  std::vector<std::pair<uint64_t, uint32_t>> class_b;
  class_b.reserve(cb.size());
  for (uint32_t v = 0; v < cb.size(); ++v) class_b.push_back({cb[v], v});
  std::sort(class_b.begin(), class_b.end());
  // Candidates for fa: faces of b whose corners have fa's colours in fa's cyclic order.
  // One is a seed; among several (a symmetric mesh's mirror images) the nearest may be,
  // when it is at most half as far as the next.
  std::vector<Seed> seeds;
  // How many faces of a name each face of b: a certain seed must be certain both ways, or
  // two mirror twins of a, one of whose neighbourhoods an edit changed, both name the other.
  std::vector<uint32_t> named(b_.face_count(), 0);
  for (uint32_t fa = 0; fa < a_.face_count(); ++fa) {
    if (fa_[fa] != kUnmatched) continue;
    auto c = a_.corners(fa);
    const uint32_t n = static_cast<uint32_t>(c.size());
    if (n == 0) continue;
    auto [lo, hi] = std::equal_range(class_b.begin(), class_b.end(), std::pair<uint64_t, uint32_t>{ca[c[0]], 0},
                                     [](auto& x, auto& y) { return x.first < y.first; });
    if (lo == hi || static_cast<size_t>(hi - lo) > kMaxClass) continue;
    double best = INFINITY, second = INFINITY;
    uint32_t best_fb = 0, best_rot = 0;
    for (auto it = lo; it != hi; ++it)
      for (uint32_t fb : b_.faces_of(it->second)) {
        auto d = b_.corners(fb);
        if (d.size() != n || fb_[fb] != kUnmatched) continue;
        for (uint32_t rot = 0; rot < n; ++rot) {
          if (d[rot] != it->second) continue;
          bool same = true;
          for (uint32_t k = 1; k < n && same; ++k) same = cb[d[(k + rot) % n]] == ca[c[k]];
          if (!same) continue;
          ++named[fb];
          double dist = distance(a_.face_centroids[fa], b_.face_centroids[fb]);
          if (dist < best) second = best, best = dist, best_fb = fb, best_rot = rot;
          else second = std::min(second, dist);
        }
      }
    if (!std::isfinite(best)) continue;
    double ambiguity = std::isfinite(second) ? (second > 0 ? best / second : 1) : 0;
    if (ambiguity == 0 || (ambiguity <= 0.5 && static_cast<size_t>(hi - lo) <= kMaxTwins))
      seeds.push_back({ambiguity, fa, best_fb, best_rot});
  }
  std::sort(seeds.begin(), seeds.end());
  auto plant = [&](const Seed& s) {
    if (!consistent(s.fa, s.fb, s.rot)) return;
    assign(s.fa, s.fb, s.rot, nullptr);
    face_exact_[s.fa] = 1;
  };
  // Certain seeds first. The nearest of several only in a part that has no anchor at all
  // (moved everywhere, and symmetric): where the part has one, growth from it is surer
  // than a guess between mirror images a twist may have swapped.
  for (const Seed& s : seeds)
    if (s.ambiguity == 0 && named[s.fb] == 1) plant(s);
  const std::vector<uint32_t>& part = components_;
  std::vector<uint8_t> anchored;
  for (uint32_t f = 0; f < a_.face_count(); ++f) {
    if (part[f] >= anchored.size()) anchored.resize(part[f] + 1, 0);
    anchored[part[f]] |= fa_[f] != kUnmatched;
  }
  for (const Seed& s : seeds)
    if (s.ambiguity > 0 && !anchored[part[s.fa]]) plant(s);
}

}  // namespace mvcs::core::matching::detail
