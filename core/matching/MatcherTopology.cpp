// Step 1b of the matching: topology seeds (core/matching/MeshMatching.h).
#include <algorithm>

#include "core/matching/ColourRefinement.h"
#include "core/matching/Matcher.h"

namespace mvcs::core::matching::detail {

namespace {

// For each vertex of `g`, whether its colour occurs once in g: (colour, vertex), sorted by
// colour, holding only colours that occur once.
std::vector<std::pair<uint64_t, uint32_t>> unique_colours(const std::vector<uint64_t>& colour) {
  std::vector<std::pair<uint64_t, uint32_t>> all;
  all.reserve(colour.size());
  for (uint32_t v = 0; v < colour.size(); ++v) all.push_back({colour[v], v});
  std::sort(all.begin(), all.end());
  std::vector<std::pair<uint64_t, uint32_t>> once;
  for (size_t i = 0; i < all.size(); ++i)
    if ((i == 0 || all[i - 1].first != all[i].first) && (i + 1 == all.size() || all[i + 1].first != all[i].first))
      once.push_back(all[i]);
  return once;
}

}  // namespace

void Matcher::topology_seeds() {
  // Only where the fast path left faces: a diff of an unchanged mesh pays nothing.
  if (std::none_of(fa_.begin(), fa_.end(), [](int32_t x) { return x == kUnmatched; })) return;
  std::vector<uint64_t> ca, cb;
  run_pair(
      o_.threads, [&] { ca = refine_colours(a_, o_.colour_rounds); }, [&] { cb = refine_colours(b_, o_.colour_rounds); });
  const auto once_a = unique_colours(ca), once_b = unique_colours(cb);
  // Partner by colour: a vertex whose colour is unique on both sides.
  std::vector<int32_t> partner(a_.vertex_count(), kUnmatched);
  for (size_t i = 0, j = 0; i < once_a.size() && j < once_b.size();) {
    if (once_a[i].first < once_b[j].first) ++i;
    else if (once_b[j].first < once_a[i].first) ++j;
    else partner[once_a[i++].second] = static_cast<int32_t>(once_b[j++].second);
  }
  std::vector<uint32_t> image;
  for (uint32_t fa = 0; fa < a_.face_count(); ++fa) {
    if (fa_[fa] != kUnmatched) continue;
    auto c = a_.corners(fa);
    image.clear();
    for (uint32_t u : c) {
      if (partner[u] == kUnmatched) break;
      image.push_back(static_cast<uint32_t>(partner[u]));
    }
    if (image.empty() || image.size() != c.size()) continue;
    const uint32_t n = static_cast<uint32_t>(c.size());
    for (uint32_t fb : b_.faces_of(image[0])) {
      auto d = b_.corners(fb);
      if (d.size() != n || fb_[fb] != kUnmatched) continue;
      uint32_t rot = static_cast<uint32_t>(std::find(d.begin(), d.end(), image[0]) - d.begin());
      bool same = true;
      for (uint32_t k = 0; k < n && same; ++k) same = d[(k + rot) % n] == image[k];
      if (same && consistent(fa, fb, rot)) {
        assign(fa, fb, rot, nullptr);
        face_exact_[fa] = 1;
        break;
      }
    }
  }
}

}  // namespace mvcs::core::matching::detail
