#include "core/matching/ColourRefinement.h"

#include <algorithm>
#include <thread>

#include "core/matching/FaceKey.h"

namespace mvcs::core::matching {
namespace {

// A strong, non-linear mixer, so that the sum of mixed neighbour colours below is a
// multiset hash rather than a sum of colours (which would collide systematically).
uint64_t spread(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

template <class Work>
void in_parallel(uint32_t n, unsigned threads, Work&& work) {
  threads = std::max(1u, std::min(threads, n / 16384 + 1));
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < threads; ++t)
    pool.emplace_back([&, t] { work(n * uint64_t(t) / threads, n * uint64_t(t + 1) / threads); });
  work(0, n / threads);
}

}  // namespace

std::vector<uint64_t> refine_colours(const distance::MeshGraph& g, int rounds, unsigned threads) {
  const uint32_t n = g.vertex_count();
  std::vector<uint64_t> colour(n), next(n);
  in_parallel(n, threads, [&](uint64_t begin, uint64_t end) {
    for (uint32_t v = static_cast<uint32_t>(begin); v < end; ++v) {
      uint64_t faces = 0;
      for (uint32_t f : g.faces_of(v)) faces += spread(g.mesh->face_size(f));
      colour[v] = detail::mix(detail::mix(0x51ed270b27f3ULL, g.neighbors_of_vertex(v).size()), faces);
    }
  });
  for (int r = 0; r < rounds; ++r) {
    in_parallel(n, threads, [&](uint64_t begin, uint64_t end) {
      for (uint32_t v = static_cast<uint32_t>(begin); v < end; ++v) {
        uint64_t around = 0;
        for (uint32_t w : g.neighbors_of_vertex(v)) around += spread(colour[w]);
        next[v] = detail::mix(colour[v], around);
      }
    });
    colour.swap(next);
  }
  return colour;
}

}  // namespace mvcs::core::matching
