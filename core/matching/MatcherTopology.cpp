// Step 1b of the matching: topology seeds (core/matching/MeshMatching.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <unordered_map>

#include "core/matching/ColourRefinement.h"
#include "core/matching/Matcher.h"
#include "core/matching/MinCostAssignment.h"

namespace mvcs::core::matching::detail {

namespace {

// A colour class larger than this (a regular grid's interior) names no face.
constexpr size_t kMaxClass = 64;
// Only between mirror twins is the nearest candidate a guess worth making: in a larger
// class (a surface of revolution, a UV sphere) a neighbour one step round is as near.
constexpr size_t kMaxTwins = 2;

// A part whose colours name no face alone (a symmetric cage, identical copies) is matched
// through the image of one face: each candidate image is carried across every edge whose
// faces agree in colour, and the one that moves the part least is the part's own.
constexpr size_t kMaxImages = 64;
// A part all of whose faces are in larger classes (a dozen identical copies, each
// symmetric) still gets its images tried, within a budget of faces carried.
constexpr size_t kMaxImagesWide = 1024;
constexpr size_t kPropagationBudget = size_t{1} << 24;

struct Seed {
  double ambiguity;  // nearest candidate's centroid distance over the second's (0: the only one)
  uint32_t fa, fb, rot;
  bool operator<(const Seed& o) const { return ambiguity != o.ambiguity ? ambiguity < o.ambiguity : fa < o.fa; }
};

// The faces of a reached from the pair (fa, fb, rot) by crossing edges: the face across an
// edge of a goes to the face across its image in b, when each edge has exactly those two
// faces, both are free, and their corners have the same colours in the same order.
struct Propagation {
  std::vector<std::array<uint32_t, 3>> pairs;  // (fa, fb, rot)
  double displacement = 0;                     // sum of the pairs' centroid distances
};

// The face other than f on the edge (u, v), if the edge has exactly two faces.
std::optional<uint32_t> across(const MeshGraph& g, uint32_t f, uint32_t u, uint32_t v) {
  std::optional<uint32_t> other;
  int faces = 0;
  for (uint32_t x : g.faces_of(u)) {
    if (!sorted_contains(g.faces_of(v), x)) continue;
    if (++faces > 2) return std::nullopt;
    if (x != f) other = x;
  }
  return faces == 2 ? other : std::nullopt;
}

// Where u is followed by v in f's corners (f traverses the edge v -> u's other way).
std::optional<uint32_t> corner_of_edge(const MeshGraph& g, uint32_t f, uint32_t u, uint32_t v) {
  auto c = g.corners(f);
  for (uint32_t i = 0; i < c.size(); ++i)
    if (c[i] == u && c[(i + 1) % c.size()] == v) return i;
  return std::nullopt;
}

// propagate()'s maps, sized to the meshes once and left clear by each call.
struct Scratch {
  std::vector<int32_t> face_b, vertex_ab, vertex_ba;  // kUnmatched where unset
  std::vector<uint8_t> used_b;
  std::vector<uint32_t> touched;  // vertices of a set in vertex_ab
  Scratch(const MeshGraph& a, const MeshGraph& b)
      : face_b(a.face_count(), kUnmatched),
        vertex_ab(a.vertex_count(), kUnmatched),
        vertex_ba(b.vertex_count(), kUnmatched),
        used_b(b.face_count(), 0) {}
};

Propagation propagate(const MeshGraph& a, const MeshGraph& b, const std::vector<uint64_t>& ca,
                      const std::vector<uint64_t>& cb, std::array<uint32_t, 3> start,
                      const std::vector<int32_t>& taken_a, const std::vector<int32_t>& taken_b, Scratch& m) {
  Propagation out;
  auto accept = [&](uint32_t fa, uint32_t fb, uint32_t rot) {
    auto c = a.corners(fa), d = b.corners(fb);
    if (c.size() != d.size() || taken_a[fa] != kUnmatched || taken_b[fb] != kUnmatched ||
        m.face_b[fa] != kUnmatched || m.used_b[fb])
      return false;
    const size_t n = c.size();
    for (size_t k = 0; k < n; ++k) {
      uint32_t u = c[k], w = d[(k + rot) % n];
      if (ca[u] != cb[w]) return false;
      int32_t x = m.vertex_ab[u], y = m.vertex_ba[w];
      if ((x != kUnmatched && x != static_cast<int32_t>(w)) || (y != kUnmatched && y != static_cast<int32_t>(u)))
        return false;
    }
    for (size_t k = 0; k < n; ++k) {
      uint32_t u = c[k], w = d[(k + rot) % n];
      if (m.vertex_ab[u] == kUnmatched) m.touched.push_back(u);
      m.vertex_ab[u] = static_cast<int32_t>(w), m.vertex_ba[w] = static_cast<int32_t>(u);
    }
    m.face_b[fa] = static_cast<int32_t>(fb);
    m.used_b[fb] = 1;
    out.pairs.push_back({fa, fb, rot});
    out.displacement += distance(a.face_centroids[fa], b.face_centroids[fb]);
    return true;
  };
  if (!accept(start[0], start[1], start[2])) return out;
  for (size_t next = 0; next < out.pairs.size(); ++next) {
    auto [fa, fb, rot] = out.pairs[next];
    auto c = a.corners(fa), d = b.corners(fb);
    const size_t n = c.size();
    for (size_t k = 0; k < n; ++k) {
      uint32_t u = c[k], v = c[(k + 1) % n], w = d[(k + rot) % n], x = d[(k + 1 + rot) % n];
      auto ga = across(a, fa, u, v), gb = across(b, fb, w, x);
      if (!ga || !gb || m.face_b[*ga] != kUnmatched) continue;
      auto i = corner_of_edge(a, *ga, v, u), j = corner_of_edge(b, *gb, x, w);
      if (!i || !j || a.corners(*ga).size() != b.corners(*gb).size()) continue;
      const uint32_t size = static_cast<uint32_t>(a.corners(*ga).size());
      accept(*ga, *gb, (*j + size - *i) % size);
    }
  }
  for (auto [fa, fb, rot] : out.pairs) m.face_b[fa] = kUnmatched, m.used_b[fb] = 0;
  for (uint32_t u : m.touched) m.vertex_ba[static_cast<uint32_t>(m.vertex_ab[u])] = kUnmatched, m.vertex_ab[u] = kUnmatched;
  m.touched.clear();
  return out;
}

// Each unanchored part's image. Identical parts (the patches of a surface of revolution,
// copies) compete for the same images: taken in part order, the first takes the image
// another moved least under, and the rest follow. So each part's options are the images
// of its pivot face that reach the most faces (a symmetry reaches as many), the least
// moved one on each part of b; parts that share a part of b are assigned to b's parts
// together, at the least total move (mean centroid distance per face). A part whose
// option another took, or of a group too large to assign, gets the best of what is
// left, as before.
void choose_part_images(const MeshGraph& a, const MeshGraph& b, const std::vector<uint64_t>& ca,
                        const std::vector<uint64_t>& cb, const std::vector<uint32_t>& parts_b,
                        const std::vector<std::pair<uint32_t, uint32_t>>& pivots, const std::vector<uint8_t>& anchored,
                        const std::function<std::vector<std::array<uint32_t, 2>>(uint32_t)>& images,
                        const std::vector<int32_t>& fa, const std::vector<int32_t>& fb,
                        const std::function<void(uint32_t, uint32_t, uint32_t)>& plant) {
  struct Option {
    uint32_t face, fb, rot;
    size_t reach;
    double moved;
  };
  constexpr size_t kMaxGroup = 512;  // rows of one assignment: O(rows^2 cols)
  Scratch scratch(a, b);
  std::vector<std::pair<uint32_t, uint32_t>> open;  // (part, pivot face)
  std::vector<std::map<uint32_t, Option>> options;  // per open part: part of b -> option
  for (auto [part, face] : pivots) {
    if (anchored[part]) continue;
    std::vector<Option> found;
    size_t most = 0;
    for (auto [image, rot] : images(face)) {
      Propagation p = propagate(a, b, ca, cb, {face, image, rot}, fa, fb, scratch);
      if (p.pairs.empty()) continue;
      found.push_back({face, image, rot, p.pairs.size(), p.displacement / static_cast<double>(p.pairs.size())});
      most = std::max(most, p.pairs.size());
    }
    std::map<uint32_t, Option> mine;
    for (const Option& o : found) {
      if (o.reach != most) continue;
      auto [it, fresh] = mine.try_emplace(parts_b[o.fb], o);
      if (!fresh && o.moved < it->second.moved) it->second = o;
    }
    open.push_back({part, face});
    options.push_back(std::move(mine));
  }
  // Groups of open parts linked through the parts of b they may take.
  std::vector<size_t> group(open.size());
  for (size_t i = 0; i < open.size(); ++i) group[i] = i;
  std::function<size_t(size_t)> root = [&](size_t i) { return group[i] == i ? i : group[i] = root(group[i]); };
  std::unordered_map<uint32_t, size_t> first_taker;
  for (size_t i = 0; i < open.size(); ++i)
    for (const auto& [pb, o] : options[i]) {
      auto [it, fresh] = first_taker.try_emplace(pb, i);
      if (!fresh) group[root(i)] = root(it->second);
    }
  std::map<size_t, std::vector<size_t>> members;
  for (size_t i = 0; i < open.size(); ++i) members[root(i)].push_back(i);
  std::vector<std::pair<double, std::pair<size_t, Option>>> chosen;  // (moved, (open index, option))
  for (const auto& [g, rows] : members) {
    if (rows.size() > kMaxGroup) continue;
    std::vector<uint32_t> cols;
    double worst = 0;
    for (size_t i : rows)
      for (const auto& [pb, o] : options[i]) cols.push_back(pb), worst = std::max(worst, o.moved);
    std::sort(cols.begin(), cols.end());
    cols.erase(std::unique(cols.begin(), cols.end()), cols.end());
    // One "none" column per row, dearer than any option; an impossible pair dearer still.
    const double alone = 1 + 2 * worst, never = 4 * alone * static_cast<double>(rows.size() + 1);
    const size_t width = cols.size() + rows.size();
    std::vector<double> cost(rows.size() * width, never);
    for (size_t r = 0; r < rows.size(); ++r) {
      for (size_t c = 0; c < cols.size(); ++c) {
        auto it = options[rows[r]].find(cols[c]);
        if (it != options[rows[r]].end()) cost[r * width + c] = it->second.moved;
      }
      cost[r * width + cols.size() + r] = alone;
    }
    std::vector<size_t> column = min_cost_assignment(cost, rows.size(), width);
    for (size_t r = 0; r < rows.size(); ++r)
      if (column[r] < cols.size()) {
        const Option& o = options[rows[r]].at(cols[column[r]]);
        chosen.push_back({o.moved, {rows[r], o}});
      }
  }
  std::sort(chosen.begin(), chosen.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<uint8_t> done(open.size(), 0);
  for (const auto& [moved, pick] : chosen) {
    const Option& o = pick.second;
    Propagation p = propagate(a, b, ca, cb, {o.face, o.fb, o.rot}, fa, fb, scratch);
    if (p.pairs.size() != o.reach) continue;
    for (auto [f, g, rot] : p.pairs) plant(f, g, rot);
    done[pick.first] = 1;
  }
  for (size_t i = 0; i < open.size(); ++i) {
    if (done[i]) continue;
    const uint32_t face = open[i].second;
    std::optional<Propagation> best;
    for (auto [image, rot] : images(face)) {
      Propagation p = propagate(a, b, ca, cb, {face, image, rot}, fa, fb, scratch);
      if (p.pairs.empty()) continue;
      auto key = [](const Propagation& q) {
        return std::pair{-static_cast<double>(q.pairs.size()), q.displacement / static_cast<double>(q.pairs.size())};
      };
      if (!best || key(p) < key(*best)) best = std::move(p);
    }
    if (best)
      for (auto [f, g, rot] : best->pairs) plant(f, g, rot);
  }
}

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
  // The images of fa: free faces of b whose corners have fa's colours in fa's cyclic order.
  auto images = [&](uint32_t fa, size_t limit) {
    std::vector<std::array<uint32_t, 2>> out;  // (fb, rot)
    auto c = a_.corners(fa);
    const uint32_t n = static_cast<uint32_t>(c.size());
    if (n == 0) return out;
    auto [lo, hi] = std::equal_range(class_b.begin(), class_b.end(), std::pair<uint64_t, uint32_t>{ca[c[0]], 0},
                                     [](auto& x, auto& y) { return x.first < y.first; });
    if (static_cast<size_t>(hi - lo) > limit) return out;
    for (auto it = lo; it != hi; ++it)
      for (uint32_t fb : b_.faces_of(it->second)) {
        auto d = b_.corners(fb);
        if (d.size() != n || fb_[fb] != kUnmatched) continue;
        for (uint32_t rot = 0; rot < n; ++rot) {
          if (d[rot] != it->second) continue;
          bool same = true;
          for (uint32_t k = 1; k < n && same; ++k) same = cb[d[(k + rot) % n]] == ca[c[k]];
          if (same) out.push_back({fb, rot});
        }
      }
    return out;
  };
  // One is a seed; among several (a symmetric mesh's mirror images) the nearest may be,
  // when it is at most half as far as the next. How many faces of a name each face of b:
  // a certain seed must be certain both ways, or two mirror twins of a, one of whose
  // neighbourhoods an edit changed, both name the other.
  std::vector<Seed> seeds;
  std::vector<uint32_t> named(b_.face_count(), 0);
  std::unordered_map<uint32_t, std::pair<size_t, uint32_t>> pivot;  // part -> (images, fa)
  for (uint32_t fa = 0; fa < a_.face_count(); ++fa) {
    if (fa_[fa] != kUnmatched) continue;
    const auto found = images(fa, kMaxClass);
    if (found.empty()) continue;
    double best = INFINITY, second = INFINITY;
    uint32_t best_fb = 0, best_rot = 0;
    for (auto [fb, rot] : found) {
      ++named[fb];
      double dist = distance(a_.face_centroids[fa], b_.face_centroids[fb]);
      if (dist < best) second = best, best = dist, best_fb = fb, best_rot = rot;
      else second = std::min(second, dist);
    }
    if (found.size() >= 2 && found.size() <= kMaxImages) {
      auto [it, fresh] = pivot.try_emplace(components_[fa], found.size(), fa);
      if (!fresh && found.size() < it->second.first) it->second = {found.size(), fa};
    }
    double ambiguity = std::isfinite(second) ? (second > 0 ? best / second : 1) : 0;
    if (ambiguity == 0 || (ambiguity <= 0.5 && found.size() <= kMaxTwins))
      seeds.push_back({ambiguity, fa, best_fb, best_rot});
  }
  std::sort(seeds.begin(), seeds.end());
  auto plant = [&](uint32_t fa, uint32_t fb, uint32_t rot) {
    if (!consistent(fa, fb, rot)) return;
    assign(fa, fb, rot, nullptr);
    face_exact_[fa] = 1;
  };
  for (const Seed& s : seeds)
    if (s.ambiguity == 0 && named[s.fb] == 1) plant(s.fa, s.fb, s.rot);
  // Parts that have no anchor now moved everywhere and are symmetric (or copies): the
  // image of the part's rarest face that moves the whole part least, carried across its
  // edges; then, where that reached nothing, the nearest of mirror twins. Where the part
  // has an anchor, growth from it is surer than a guess between mirror images a twist
  // may have swapped.
  std::vector<uint8_t> anchored;
  auto find_anchored = [&] {
    anchored.assign(anchored.size(), 0);
    for (uint32_t f = 0; f < a_.face_count(); ++f) {
      if (components_[f] >= anchored.size()) anchored.resize(components_[f] + 1, 0);
      anchored[components_[f]] |= fa_[f] != kUnmatched;
    }
  };
  find_anchored();
  std::vector<std::pair<uint32_t, uint32_t>> pivots;  // (part, fa), in part order: deterministic
  for (auto& [part, choice] : pivot) pivots.push_back({part, choice.second});
  std::vector<uint32_t> part_faces(anchored.size(), 0), rarest(anchored.size(), UINT32_MAX);
  std::vector<size_t> rarest_class(anchored.size(), SIZE_MAX);
  for (uint32_t f = 0; f < a_.face_count(); ++f) {
    const uint32_t part = components_[f];
    ++part_faces[part];
    if (anchored[part] || pivot.count(part) || a_.corners(f).empty()) continue;
    auto [lo, hi] = std::equal_range(class_b.begin(), class_b.end(), std::pair<uint64_t, uint32_t>{ca[a_.corners(f)[0]], 0},
                                     [](auto& x, auto& y) { return x.first < y.first; });
    const size_t k = static_cast<size_t>(hi - lo);
    if (k > 0 && k < rarest_class[part]) rarest_class[part] = k, rarest[part] = f;
  }
  for (uint32_t part = 0; part < anchored.size(); ++part)
    if (rarest[part] != UINT32_MAX && rarest_class[part] <= kMaxImagesWide &&
        rarest_class[part] * part_faces[part] <= kPropagationBudget)
      pivots.push_back({part, rarest[part]});
  std::sort(pivots.begin(), pivots.end());
  choose_part_images(
      a_, b_, ca, cb, connected_components(b_), pivots, anchored,
      [&](uint32_t face) { return images(face, kMaxImagesWide); }, fa_, fb_, plant);
  find_anchored();
  for (const Seed& s : seeds)
    if (s.ambiguity > 0 && !anchored[components_[s.fa]]) plant(s.fa, s.fb, s.rot);
}

}  // namespace mvcs::core::matching::detail
