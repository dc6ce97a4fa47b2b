#include "core/matching/Alignment.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/UnionFind.h"
#include "core/geometry/Box.h"
#include "core/geometry/Polygon.h"
#include "core/geometry/SimilarityAgreement.h"
#include "core/matching/ColourRefinement.h"
#include "core/matching/FaceKey.h"
#include "core/spatial/PointIndex.h"

namespace mvcs::core::matching {
namespace {

using distance::MeshGraph;
using distance::sorted_contains;
using geometry::Similarity;
using geometry::Vec3;

// Enough pairs to fix a similarity and outvote a near-degenerate (flat) start.
constexpr size_t kLocalPairs = 16;
constexpr size_t kAnchorSample = 64;
constexpr size_t kQuickVote = 16;
constexpr size_t kRefineSample = 20000;
// Identical copies of a part (teeth, bolts) each get the whole budget, up to this many.
constexpr size_t kMaxCopies = 64;

struct Rng {
  uint64_t state;
  uint64_t next() {
    uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  size_t below(size_t n) { return static_cast<size_t>(next() % n); }
};

// Whether g has a face with exactly these corners in this cyclic order.
bool has_face(const MeshGraph& g, const std::vector<uint32_t>& cycle) {
  const size_t n = cycle.size();
  for (uint32_t f : g.faces_of(cycle[0])) {
    auto c = g.corners(f);
    if (c.size() != n) continue;
    for (size_t r = 0; r < n; ++r) {
      bool same = true;
      for (size_t k = 0; k < n && same; ++k) same = c[(k + r) % n] == cycle[k];
      if (same) return true;
    }
  }
  return false;
}

struct Part {
  std::vector<uint32_t> vertices, faces;
};

// Connected parts of a (vertices joined by faces), numbered by their lowest vertex.
std::vector<Part> connected_parts(const MeshGraph& g) {
  UnionFind uf(g.vertex_count());
  for (uint32_t f = 0; f < g.face_count(); ++f) {
    auto c = g.corners(f);
    for (uint32_t v : c) uf.unite(c[0], v);
  }
  std::vector<int32_t> id(g.vertex_count(), -1);
  std::vector<Part> parts;
  for (uint32_t v = 0; v < g.vertex_count(); ++v) {
    uint32_t r = uf.find(v);
    if (id[r] < 0) {
      id[r] = static_cast<int32_t>(parts.size());
      parts.emplace_back();
    }
    parts[static_cast<size_t>(id[r])].vertices.push_back(v);
  }
  for (uint32_t f = 0; f < g.face_count(); ++f)
    if (g.mesh->face_size(f) > 0) parts[static_cast<size_t>(id[uf.find(g.corners(f)[0])])].faces.push_back(f);
  return parts;
}

// Up to n members of `all`, evenly spread.
std::vector<uint32_t> spread_sample(const std::vector<uint32_t>& all, size_t n) {
  if (all.size() <= n) return all;
  std::vector<uint32_t> s;
  for (size_t i = 0; i < n; ++i) s.push_back(all[i * all.size() / n]);
  return s;
}

struct Votes {
  size_t loose = 0, tight = 0;
  // How far the part's centre moves, in thousandths of its size: of identical copies of a
  // part that each moved, the nearest is the part's own (every symmetry of one copy moves
  // the centre alike, so the simplicity still decides between those).
  double shift = 0;
  double simplicity = 0;  // higher is simpler
  bool operator<(const Votes& o) const {
    if (loose != o.loose) return loose < o.loose;
    if (tight != o.tight) return tight < o.tight;
    if (shift != o.shift) return shift > o.shift;
    return simplicity < o.simplicity;
  }
};

// s with a rotation within 1e-9 of a signed permutation made that permutation, a scale
// within 1e-9 (relative) of a number of 6 significant digits made that number, and
// translation components within 1e-12 of `extent` (the meshes' size) made 0.
Similarity tidied(Similarity s, double extent) {
  bool permutation = true;
  auto rotation = s.rotation;
  for (auto& row : rotation)
    for (double& r : row) {
      double n = std::round(r);
      if (std::abs(r - n) > 1e-9) permutation = false;
      r = n;
    }
  if (permutation) s.rotation = rotation;
  if (s.scale > 0) {
    double digits = std::pow(10.0, 5 - std::floor(std::log10(s.scale)));
    double nice = std::round(s.scale * digits) / digits;
    if (std::abs(nice - s.scale) <= 1e-9 * s.scale) s.scale = nice;
  }
  for (double& t : s.translation)
    if (std::abs(t) <= 1e-12 * extent) t = 0;
  return s;
}

// How simple a transform reads: a turn of fewer degrees, and no mirror, is simpler.
double simplicity(const Similarity& s) {
  auto r = geometry::read_similarity(s);
  return -(r.degrees + (r.mirror_axis >= 0 ? 360 : 0));
}

// The state of one search: both graphs' colours and b's index, shared by all parts.
class Search {
 public:
  Search(const MeshGraph& a, const MeshGraph& b, const AlignOptions& o) : a_(a), b_(b), o_(o) {
    geometry::Box box;
    for (uint32_t v = 0; v < b.vertex_count(); ++v)
      if (geometry::is_finite(b.position(v))) box.add(b.position(v));
    diagonal_ = box.diagonal();
    auto classes = [&](const MeshGraph& g, std::vector<uint64_t>& colour, Class& members) {
      colour = refine_colours(g, o.colour_rounds, 1);
      members.reserve(colour.size());
      for (uint32_t v = 0; v < g.vertex_count(); ++v) members.push_back({colour[v], v});
      std::sort(members.begin(), members.end());
    };
    if (o.threads < 2) {
      classes(a, colour_a_, class_a_);
      classes(b, colour_b_, class_b_);
      index_.emplace(positions(b), ids(b.vertex_count()));
      return;
    }
    std::jthread other([&] { classes(a, colour_a_, class_a_); });
    index_.emplace(positions(b), ids(b.vertex_count()));
    classes(b, colour_b_, class_b_);
  }

  // The best transform carrying the part onto b, with its coverage (snap tolerance).
  // Faces landing on a vertex of `taken` (b's vertices, or empty) carry no vote: those are
  // another part's image, so identical copies of a part find one image each.
  std::optional<PartTransform> fit(const Part& part, uint64_t seed, const std::vector<uint8_t>& taken = {}) const {
    const auto& vertices = part.vertices;
    if (vertices.size() < 3 || part.faces.empty() || !(diagonal_ > 0)) return std::nullopt;
    Rng rng{seed};
    std::vector<uint32_t> unique;
    for (uint32_t u : vertices)
      if (class_size(class_a_, colour_a_[u]) == 1 && class_size(class_b_, colour_a_[u]) == 1) unique.push_back(u);
    const std::vector<uint32_t> vote = spread_sample(part.faces, o_.vote_sample);
    int tries = static_cast<int>(std::min<size_t>(static_cast<size_t>(o_.hypotheses), 8 * vertices.size()));
    // Ranked by faces carried, then by faces carried within round-off, then the simpler
    // reading (no mirror, the smaller turn): a symmetric part is carried onto itself by
    // several transforms, and the one that reads as what the user did should win.
    geometry::Box box;
    std::vector<Vec3> finite;
    for (uint32_t u : vertices)
      if (geometry::is_finite(a_.position(u))) finite.push_back(a_.position(u)), box.add(a_.position(u));
    const Vec3 centre = geometry::centroid(std::span<const Vec3>(finite));
    const double size = box.diagonal() > 0 ? box.diagonal() : 1;
    std::optional<Similarity> best;
    Votes best_votes;
    auto consider = [&](std::optional<Similarity> h) {
      if (!h) return;
      // Most hypotheses of a part that did not move rigidly carry nothing: a few faces tell.
      if (vote.size() > kQuickVote && carried_faces(*h, spread_sample(vote, kQuickVote), taken).loose == 0) return;
      Votes votes = carried_faces(*h, vote, taken);
      votes.shift = std::round(1000 * geometry::distance(h->apply(centre), centre) / size);
      votes.simplicity = simplicity(*h);
      if (!best || best_votes < votes) best_votes = votes, best = h;
    };
    if (unique.size() >= 4) {
      // Colours single out vertices: a random unique one and its partner fix the transform.
      for (int t = 0; t < tries && best_votes.tight < vote.size(); ++t) {
        uint32_t u = unique[rng.below(unique.size())];
        consider(hypothesis(u, members(class_b_, colour_a_[u]).first->second, 0, rng));
      }
    } else {
      // A symmetric part: every partner of the vertex with the rarest colour, and every
      // first neighbour's partner, so that each of the part's symmetries is tried once.
      uint32_t u = vertices[0];
      size_t rarest = SIZE_MAX;
      for (uint32_t v : vertices) {
        size_t k = class_size(class_b_, colour_a_[v]);
        if (k > 0 && k < rarest) rarest = k, u = v;
      }
      // Partners nearest the part first: when identical copies of the part share the
      // colours, the budget goes to the copies that can be this part's image.
      auto [lo, hi] = members(class_b_, colour_a_[u]);
      std::vector<std::pair<double, uint32_t>> partners;
      for (auto it = lo; it != hi; ++it)
        if (taken.empty() || !taken[it->second])
          partners.push_back({geometry::distance(b_.position(it->second), centre), it->second});
      std::sort(partners.begin(), partners.end());
      // The budget is per copy: b holds rarest / (the part's own members) images of it.
      size_t own = 0;
      for (uint32_t v : vertices) own += colour_a_[v] == colour_a_[u];
      tries *= static_cast<int>(std::clamp<size_t>(rarest / std::max<size_t>(own, 1), 1, kMaxCopies));
      const size_t valence = a_.neighbors_of_vertex(u).size();
      tries *= 2;
      for (size_t i = 0; i < partners.size() && tries > 0; ++i)
        for (size_t first = 0; first < std::max<size_t>(valence, 1); ++first)
          for (size_t second = 0; second < 2; ++second, --tries) consider(hypothesis(u, partners[i].second, first, rng, second));
    }
    if (!best || best_votes.loose == 0) return std::nullopt;
    const std::vector<uint32_t> refine = spread_sample(vertices, kRefineSample);
    // Refit on the pairs carried ever closer: slightly moved vertices (a sculpt's falloff)
    // pull a least-squares fit off by more than round-off, exact ones do not.
    const double tolerances[] = {o_.inlier_tolerance, std::sqrt(o_.inlier_tolerance * o_.snap_tolerance),
                                 o_.snap_tolerance};
    for (double tolerance : tolerances) {
      auto pairs = carried(*best, refine, tolerance);
      if (pairs.size() < 4) break;
      std::vector<Vec3> p, q;
      for (auto [u, w] : pairs) p.push_back(a_.position(u)), q.push_back(b_.position(w));
      if (auto s = geometry::fit_similarity(p, q)) best = s;
    }
    // An axis swap or unit change fitted in floating point is 1e-16 off its exact
    // matrix; the exact one, when it carries as many vertices, is what the user did
    // (and turns 1.5 into 1.5, not 1.4999999999999998).
    const Similarity exact = tidied(*best, diagonal_);
    if (carried(exact, refine, o_.snap_tolerance).size() >= carried(*best, refine, o_.snap_tolerance).size())
      best = exact;
    PartTransform out;
    out.transform = *best;
    out.vertices = static_cast<uint32_t>(vertices.size());
    out.coverage = static_cast<double>(carried(*best, refine, o_.snap_tolerance).size()) / refine.size();
    return out;
  }

  // Which of `vertices` the transform carries to within tolerance (of the diagonal) of
  // a vertex of b: (a vertex, b vertex) pairs.
  std::vector<std::pair<uint32_t, uint32_t>> carried(const Similarity& s, const std::vector<uint32_t>& vertices,
                                                     double tolerance) const {
    std::vector<std::pair<uint32_t, uint32_t>> out;
    const double reach = tolerance * diagonal_;
    for (uint32_t u : vertices) {
      auto hit = index_->nearest(s.apply(a_.position(u)), 1);
      if (!hit.empty() && hit[0].distance <= reach) out.emplace_back(u, hit[0].id);
    }
    return out;
  }

  // How many of `faces` the transform carries onto a face of b with the same corners in
  // the same cyclic order (so a mirror image of a symmetric mesh is not its identity):
  // within the inlier tolerance, and within the snap tolerance.
  Votes carried_faces(const Similarity& s, const std::vector<uint32_t>& faces,
                      const std::vector<uint8_t>& taken = {}) const {
    const double reach = o_.inlier_tolerance * diagonal_, exact = o_.snap_tolerance * diagonal_;
    Votes votes;
    std::vector<uint32_t> image;
    for (uint32_t f : faces) {
      image.clear();
      bool tight = true;
      for (uint32_t u : a_.corners(f)) {
        auto hit = index_->nearest(s.apply(a_.position(u)), 1);
        if (hit.empty() || hit[0].distance > reach) break;
        tight = tight && hit[0].distance <= exact;
        if (!taken.empty() && taken[hit[0].id]) break;
        image.push_back(hit[0].id);
      }
      if (image.size() != a_.mesh->face_size(f) || !has_face(b_, image)) continue;
      ++votes.loose;
      votes.tight += tight;
    }
    return votes;
  }

  double diagonal() const { return diagonal_; }

 private:
  using Class = std::vector<std::pair<uint64_t, uint32_t>>;

  static std::vector<Vec3> positions(const MeshGraph& g) {
    std::vector<Vec3> p;
    for (uint32_t v = 0; v < g.vertex_count(); ++v) p.push_back(g.position(v));
    return p;
  }
  static std::vector<uint32_t> ids(uint32_t n) {
    std::vector<uint32_t> i(n);
    for (uint32_t v = 0; v < n; ++v) i[v] = v;
    return i;
  }
  static std::pair<Class::const_iterator, Class::const_iterator> members(const Class& c, uint64_t colour) {
    return std::equal_range(c.begin(), c.end(), std::pair<uint64_t, uint32_t>{colour, 0},
                            [](auto& x, auto& y) { return x.first < y.first; });
  }
  static size_t class_size(const Class& c, uint64_t colour) {
    auto [lo, hi] = members(c, colour);
    return static_cast<size_t>(hi - lo);
  }

  // A local correspondence grown from the pair u -> w, and the similarity that fits it. Among a neighbour's possible partners (equal colour, agreeing
  // adjacency) the one that best keeps its distances to the pairs so far, scaled as the
  // first pair of edges was, is taken: a similarity keeps distance ratios, so on a
  // symmetric part this picks one of the part's symmetries rather than a scramble.
  std::optional<Similarity> hypothesis(uint32_t u, uint32_t w, size_t first, Rng& rng, size_t second = SIZE_MAX) const {
    std::vector<std::pair<uint32_t, uint32_t>> pairs{{u, w}};
    double scale = 0;
    std::vector<std::pair<double, uint32_t>> options;
    for (size_t next = 0; next < pairs.size() && pairs.size() < kLocalPairs; ++next) {
      auto [x, y] = pairs[next];
      for (uint32_t n : a_.neighbors_of_vertex(x)) {
        if (pairs.size() >= kLocalPairs) break;
        if (std::any_of(pairs.begin(), pairs.end(), [&](auto& p) { return p.first == n; })) continue;
        options.clear();
        for (uint32_t m : b_.neighbors_of_vertex(y))
          if (colour_b_[m] == colour_a_[n] && adjacency_agrees(pairs, n, m)) options.push_back({distortion(pairs, n, m, scale), m});
        if (options.empty()) continue;
        double least = std::min_element(options.begin(), options.end())->first;
        std::erase_if(options, [&](auto& o) { return o.first > least + 1e-6; });
        // The first neighbour's partner sets the turn about the first pair, the second's
        // the side (a mirror or not): the caller's picks; later ties (a symmetric
        // neighbourhood) at random.
        const size_t pick = scale == 0                                   ? first
                            : pairs.size() == 2 && second != SIZE_MAX ? second
                                                                      : rng.below(options.size());
        uint32_t m = options[pick % options.size()].second;
        if (scale == 0) {
          double da = geometry::distance(a_.position(n), a_.position(x));
          if (da > 0) scale = geometry::distance(b_.position(m), b_.position(y)) / da;
        }
        pairs.emplace_back(n, m);
      }
    }
    if (pairs.size() < 4) return std::nullopt;
    std::vector<Vec3> p, q;
    for (auto [x, y] : pairs) p.push_back(a_.position(x)), q.push_back(b_.position(y));
    for (const Vec3& v : p)
      if (!geometry::is_finite(v)) return std::nullopt;
    for (const Vec3& v : q)
      if (!geometry::is_finite(v)) return std::nullopt;
    return geometry::fit_similarity(p, q);
  }

  // Whether n -> m keeps every pair's adjacency to n and uses no b vertex twice.
  bool adjacency_agrees(const std::vector<std::pair<uint32_t, uint32_t>>& pairs, uint32_t n, uint32_t m) const {
    for (auto [k, l] : pairs)
      if (l == m || sorted_contains(a_.neighbors_of_vertex(n), k) != sorted_contains(b_.neighbors_of_vertex(m), l))
        return false;
    return true;
  }

  // How far n -> m bends the distances to the pairs so far, relative to their length
  // (0 while the scale is unknown).
  double distortion(const std::vector<std::pair<uint32_t, uint32_t>>& pairs, uint32_t n, uint32_t m,
                    double scale) const {
    if (scale == 0) return 0;
    double sum = 0;
    for (auto [k, l] : pairs) {
      double da = scale * geometry::distance(a_.position(n), a_.position(k));
      double db = geometry::distance(b_.position(m), b_.position(l));
      sum += std::abs(da - db) / (da + db + 1e-300);
    }
    return sum;
  }

  const MeshGraph& a_;
  const MeshGraph& b_;
  const AlignOptions& o_;
  std::optional<spatial::PointIndex> index_;
  double diagonal_ = 0;
  std::vector<uint64_t> colour_a_, colour_b_;
  Class class_a_, class_b_;
};

// Whether each part has enough faces at bit-identical positions in b (corners in the
// same cyclic order, so the mirror image of a symmetric part is no anchor) to stay where
// it is.
std::vector<uint8_t> anchored_parts(const MeshGraph& a, const MeshGraph& b, const std::vector<Part>& parts,
                                    double share) {
  std::vector<std::pair<detail::PositionBits, uint32_t>> at;
  at.reserve(b.vertex_count());
  for (uint32_t v = 0; v < b.vertex_count(); ++v) at.push_back({detail::position_bits(b, v), v});
  std::sort(at.begin(), at.end());
  // Some b face with the face's corner positions in order; twins at one position tried.
  auto kept = [&](uint32_t f) {
    auto c = a.corners(f);
    auto twins = [&](uint32_t u) {
      return std::equal_range(at.begin(), at.end(), std::pair<detail::PositionBits, uint32_t>{detail::position_bits(a, u), 0},
                              [](auto& x, auto& y) { return x.first < y.first; });
    };
    auto [lo, hi] = twins(c[0]);
    for (auto it = lo; it != hi; ++it)
      for (uint32_t g : b.faces_of(it->second)) {
        auto d = b.corners(g);
        if (d.size() != c.size()) continue;
        for (size_t r = 0; r < d.size(); ++r) {
          bool same = true;
          for (size_t k = 0; k < c.size() && same; ++k)
            same = detail::position_bits(b, d[(k + r) % d.size()]) == detail::position_bits(a, c[k]);
          if (same) return true;
        }
      }
    return false;
  };
  std::vector<uint8_t> anchored(parts.size(), 0);
  for (size_t i = 0; i < parts.size(); ++i) {
    auto sample = spread_sample(parts[i].faces, kAnchorSample);
    size_t hits = 0;
    for (uint32_t f : sample) hits += kept(f);
    anchored[i] = parts[i].vertices.size() < 3 || sample.empty() ||
                  static_cast<double>(hits) >= share * static_cast<double>(sample.size());
  }
  return anchored;
}

}  // namespace

// A self-symmetric part (a box) fits each of its symmetries alike, so parts that moved
// together may each have been read differently. Each part goes with the transform that
// carries the most parts, among those that carry it exactly (one mirror for the whole
// chest, not two readings of its boxes). Skipped where parts x transforms is large.
void share_transforms(const Search& search, const std::vector<Part>& parts, const std::vector<PartTransform>& found,
                      std::vector<int32_t>& part_transform, double tolerance) {
  constexpr size_t kMaxChecks = 100000;
  if (found.size() < 2 || parts.size() * found.size() > kMaxChecks) return;
  std::vector<std::vector<uint8_t>> carries(parts.size(), std::vector<uint8_t>(found.size(), 0));
  std::vector<size_t> reach(found.size(), 0);
  for (size_t i = 0; i < parts.size(); ++i) {
    if (part_transform[i] < 0) continue;
    const auto sample = spread_sample(parts[i].vertices, kAnchorSample);
    for (size_t k = 0; k < found.size(); ++k)
      if (search.carried(found[k].transform, sample, tolerance).size() == sample.size()) carries[i][k] = 1, ++reach[k];
  }
  for (size_t i = 0; i < parts.size(); ++i) {
    if (part_transform[i] < 0) continue;
    size_t best = static_cast<size_t>(part_transform[i]);
    for (size_t k = 0; k < found.size(); ++k)
      if (carries[i][k] && (!carries[i][best] || reach[k] > reach[best])) best = k;
    part_transform[i] = static_cast<int32_t>(best);
  }
}

Alignment find_alignment(const MeshGraph& a, const MeshGraph& b, const AlignOptions& o) {
  Alignment out;
  out.vertex_transform.assign(a.vertex_count(), -1);
  if (!o.enabled || a.vertex_count() < 3 || b.vertex_count() < 3) return out;
  const auto parts = connected_parts(a);
  const auto anchored = anchored_parts(a, b, parts, o.anchored_share);
  Part moving;
  for (size_t i = 0; i < parts.size(); ++i)
    if (!anchored[i]) {
      moving.vertices.insert(moving.vertices.end(), parts[i].vertices.begin(), parts[i].vertices.end());
      moving.faces.insert(moving.faces.end(), parts[i].faces.begin(), parts[i].faces.end());
    }
  if (moving.vertices.empty()) return out;

  const Search search(a, b, o);
  geometry::Box box_a;
  for (uint32_t u : moving.vertices)
    if (geometry::is_finite(a.position(u))) box_a.add(a.position(u));
  std::vector<PartTransform> found;
  std::vector<uint8_t> placed(parts.size(), 0);
  bool placed_any = false;
  // One transform for everything that moved, then one per part it does not carry.
  if (auto whole = search.fit(moving, 1); whole && whole->coverage >= o.min_coverage &&
                                          !geometry::is_identity(whole->transform, box_a.diagonal(), o.snap_tolerance * search.diagonal())) {
    found.push_back({whole->transform, 0, 0, 0});
    for (size_t i = 0; i < parts.size(); ++i) {
      if (anchored[i]) continue;
      auto sample = spread_sample(parts[i].vertices, kRefineSample);
      double share = static_cast<double>(search.carried(whole->transform, sample, o.snap_tolerance).size()) /
                     static_cast<double>(sample.size());
      if (share >= o.min_coverage) placed[i] = 1, placed_any = true;
    }
  }
  std::vector<int32_t> part_transform(parts.size(), -1);
  std::vector<uint8_t> taken(b.vertex_count(), 0);
  for (size_t i = 0; i < parts.size(); ++i) {
    // A vertex no face uses (or a part too small to fit) goes with the whole mesh when
    // the whole mesh's transform lands it on a vertex of b.
    const bool tiny = parts[i].faces.empty() || parts[i].vertices.size() < 3;
    if (tiny && placed_any &&
        search.carried(found[0].transform, parts[i].vertices, o.snap_tolerance).size() == parts[i].vertices.size())
      part_transform[i] = 0;
    if (anchored[i]) continue;
    if (placed[i]) {
      part_transform[i] = 0;
      continue;
    }
    // A part that moved but fits no transform of its own (sculpted beyond recognition)
    // is still best seen in the frame everything else moved to.
    auto fit = search.fit(parts[i], 1000 + i, taken);
    if (!fit || fit->coverage < o.min_coverage) {
      if (!found.empty() && placed_any) part_transform[i] = 0;
      continue;
    }
    geometry::Box box;
    for (uint32_t u : parts[i].vertices)
      if (geometry::is_finite(a.position(u))) box.add(a.position(u));
    if (geometry::is_identity(fit->transform, box.diagonal(), o.snap_tolerance * search.diagonal())) continue;
    const double reach = o.inlier_tolerance * search.diagonal();
    size_t k = 0;
    while (k < found.size() && !geometry::agree_on(found[k].transform, fit->transform, box, reach)) ++k;
    if (k == found.size()) found.push_back({fit->transform, 0, 0, 0});
    part_transform[i] = static_cast<int32_t>(k);
    for (auto [u, w] : search.carried(fit->transform, parts[i].vertices, o.snap_tolerance)) taken[w] = 1;
  }
  share_transforms(search, parts, found, part_transform, o.snap_tolerance);
  // Tally, order by size, and renumber.
  std::vector<double> carried(found.size(), 0);
  for (size_t i = 0; i < parts.size(); ++i) {
    int32_t k = part_transform[i];
    if (k < 0) continue;
    auto& t = found[static_cast<size_t>(k)];
    ++t.parts;
    t.vertices += static_cast<uint32_t>(parts[i].vertices.size());
    auto sample = spread_sample(parts[i].vertices, kRefineSample);
    carried[static_cast<size_t>(k)] += static_cast<double>(search.carried(t.transform, sample, o.snap_tolerance).size()) *
                                        static_cast<double>(parts[i].vertices.size()) / static_cast<double>(sample.size());
  }
  std::vector<size_t> order;
  for (size_t k = 0; k < found.size(); ++k)
    if (found[k].vertices > 0) {
      found[k].coverage = carried[k] / found[k].vertices;
      order.push_back(k);
    }
  std::stable_sort(order.begin(), order.end(), [&](size_t x, size_t y) { return found[x].vertices > found[y].vertices; });
  std::vector<int32_t> renumber(found.size(), -1);
  for (size_t k = 0; k < order.size(); ++k) {
    renumber[order[k]] = static_cast<int32_t>(k);
    out.transforms.push_back(found[order[k]]);
  }
  for (size_t i = 0; i < parts.size(); ++i)
    if (part_transform[i] >= 0)
      for (uint32_t u : parts[i].vertices) out.vertex_transform[u] = renumber[static_cast<size_t>(part_transform[i])];
  out.whole = out.transforms.size() == 1 &&
              std::all_of(out.vertex_transform.begin(), out.vertex_transform.end(), [](int32_t k) { return k == 0; });
  return out;
}

Mesh aligned_mesh(const MeshGraph& ga, const MeshGraph& b, const Alignment& alignment, const AlignOptions& o) {
  Mesh m = *ga.mesh;
  if (alignment.empty()) return m;
  std::vector<Vec3> points;
  std::vector<uint32_t> ids;
  geometry::Box box;
  for (uint32_t v = 0; v < b.vertex_count(); ++v) {
    points.push_back(b.position(v));
    ids.push_back(v);
    if (geometry::is_finite(points.back())) box.add(points.back());
  }
  const spatial::PointIndex index(std::move(points), std::move(ids));
  const double reach = o.snap_tolerance * box.diagonal();
  for (uint32_t v = 0; v < ga.vertex_count(); ++v) {
    int32_t k = alignment.vertex_transform[v];
    if (k < 0) continue;
    Vec3 p = alignment.transforms[static_cast<size_t>(k)].transform.apply(ga.position(v));
    auto hit = index.nearest(p, 1);
    if (!hit.empty() && hit[0].distance <= reach) p = b.position(hit[0].id);
    for (int c = 0; c < 3; ++c) m.positions[3 * size_t(v) + c] = p[c];
  }
  // A normal pool entry turns with the first corner that uses it.
  std::vector<uint8_t> turned(m.normals.size() / 3, 0);
  for (size_t corner = 0; corner < m.corner_normals.size(); ++corner) {
    uint32_t n = m.corner_normals[corner];
    if (n == kNone || n >= turned.size() || turned[n]) continue;
    int32_t k = alignment.vertex_transform[m.corner_vertices[corner]];
    if (k < 0) continue;
    turned[n] = 1;
    Vec3 t = alignment.transforms[static_cast<size_t>(k)].transform.turn(
        {m.normals[3 * size_t(n)], m.normals[3 * size_t(n) + 1], m.normals[3 * size_t(n) + 2]});
    for (int c = 0; c < 3; ++c) m.normals[3 * size_t(n) + c] = t[c];
  }
  return m;
}

}  // namespace mvcs::core::matching
