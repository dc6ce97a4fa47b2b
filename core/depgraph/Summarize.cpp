#include "core/depgraph/Summarize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include "core/depgraph/FaceInstances.h"
#include "core/distance/TriangleDistance.h"
#include "core/geometry/Box.h"
#include "core/geometry/Polygon.h"
#include "core/spatial/PointIndex.h"

namespace mvcs::core::depgraph {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr uint32_t kNone = 0xFFFFFFFFu;

using geometry::Box;
using geometry::Vec3;

// Face geometry in normalized coordinates: fan triangles, centroid, bounding radius.
struct Geometry {
  std::vector<uint32_t> tri_begin;  // per instance, into tris; size instances+1
  std::vector<geometry::Triangle> tris;
  std::vector<Vec3> centroid;
  std::vector<double> radius;
  std::vector<Box> box;
};

// One delta's faces (added and deleted), with a spatial index over their centroids once
// a distance needs it.
struct Leaf {
  std::vector<uint32_t> faces;  // instances
  Box box;
  double max_radius = 0;
  std::unique_ptr<spatial::PointIndex> index;
};

struct Pair {
  uint32_t a = kNone, b = kNone;
  bool dep_ab = false, dep_ba = false;  // spatial dependence, direct or implied
  bool spatial_edge = false;            // a spatial edge of the graph (not reduced away)
  bool temporal = false;
  double cancel_area = 0;               // area of faces one adds and the other deletes
  std::vector<uint32_t> shared;         // those faces
  // Dx: lb <= Dx <= ub; ub is achieved by the faces (wa, wb) while both are live.
  double lb = 0, ub = kInf;
  uint32_t wa = kNone, wb = kNone;
  bool exact = false;
  uint32_t version = 0;
  bool alive = true;
  bool graph_edge() const { return spatial_edge || temporal; }
};

struct Node {
  bool alive = false;
  std::vector<uint32_t> leaves;  // delta indices, ascending
  double add_area = 0, del_area = 0;
  Box box;                        // of all faces of its leaves, normalized
  std::unordered_map<uint32_t, uint32_t> adj;  // neighbour node -> pair
};

struct Entry {
  double cost;
  uint32_t pair, version, m_stamp;
  bool exact;
  bool operator>(const Entry& o) const { return cost > o.cost; }
};

class Contractor {
 public:
  Contractor(const std::vector<Delta>& deltas, const FaceInstances& faces, const SummaryOptions& o)
      : deltas_(deltas), opt_(o), n_(deltas.size()), fi_(faces) {}

  Summary run() {
    Summary s;
    s.deltas = n_;
    if (n_ <= 1) return s;
    build_geometry();
    build_graph();
    m_ = n_;
    size_t held = opt_.hold_out_initial ? 0 : kNone;
    for (uint32_t p = 0; p < pairs_.size(); ++p) push(p);
    while (m_ > 1) {
      if (m_ == 2 && held != kNone && nodes_[held].alive) {
        // Only the held-out node and one other remain: merge them.
        uint32_t other = kNone;
        for (uint32_t v = 0; v < nodes_.size(); ++v)
          if (v != held && nodes_[v].alive) other = v;
        uint32_t p = pair_between(uint32_t(held), other);
        double c = current_cost(p);
        contract(p, c, s);
        continue;
      }
      if (heap_.empty()) throw std::logic_error("depgraph: no contractible edge left");
      Entry e = heap_.top();
      heap_.pop();
      Pair& p = pairs_[e.pair];
      if (!p.alive || p.version != e.version) continue;
      if (touches_held(p)) continue;
      if (!e.exact || e.m_stamp != m_) {
        double c = current_cost(e.pair);
        if (!heap_.empty() && c > heap_.top().cost) {
          heap_.push({c, e.pair, p.version, uint32_t(m_), true});
          continue;
        }
        e.cost = c;
      }
      if (!contractible(e.pair)) continue;  // stays so until an end merges (new pairs then)
      contract(e.pair, e.cost, s);
    }
    return s;
  }

 private:
  const std::vector<Delta>& deltas_;
  SummaryOptions opt_;
  size_t n_;
  const FaceInstances& fi_;
  Geometry geo_;
  std::vector<Leaf> leaves_;
  std::vector<uint8_t> dead_;
  std::vector<Node> nodes_;
  std::vector<Pair> pairs_;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> heap_;
  size_t m_ = 0;
  std::vector<uint32_t> stamp_;
  uint32_t stamp_now_ = 0;
  // A topological order of the alive nodes under spatial edges: paths only go forward,
  // so a path search from A to B looks only between them.
  std::vector<uint32_t> seq_, pos_;

  void build_geometry() {
    Box all;
    for (const auto& d : deltas_)
      for (const DeltaFaces* fs : {&d.added, &d.deleted}) {
        if (fs->offsets.size() != fs->keys.size() + 1 || fs->offsets.back() != fs->corners.size())
          throw std::invalid_argument("depgraph: face offsets do not match the corners");
        for (const auto& c : fs->corners) all.add(c);
      }
    double ext = 0;
    if (!all.empty())
      for (int k = 0; k < 3; ++k) ext = std::max(ext, all.hi[k] - all.lo[k]);
    double scale = ext > 0 && std::isfinite(ext) ? 1.0 / ext : 1.0;
    size_t ni = fi_.size();
    geo_.tri_begin.assign(ni + 1, 0);
    geo_.centroid.resize(ni);
    geo_.radius.resize(ni);
    geo_.box.resize(ni);
    geo_.tris.reserve(ni);
    for (size_t i = 0; i < ni; ++i) {
      auto corners = fi_.corners(deltas_, uint32_t(i));
      std::vector<Vec3> pts;
      pts.reserve(corners.size());
      for (const Vec3& c : corners) pts.push_back(geometry::scaled(geometry::sub(c, all.lo), scale));
      geo_.tri_begin[i] = uint32_t(geo_.tris.size());
      if (pts.empty()) pts.push_back({0, 0, 0});
      geometry::for_each_fan_triangle(uint32_t(pts.size()), [&](uint32_t a, uint32_t b, uint32_t c) {
        geo_.tris.push_back({pts[a], pts[b], pts[c]});
      });
      const Vec3 cen = geometry::centroid(pts);
      double r = 0;
      Box bx;
      for (const auto& p : pts) {
        r = std::max(r, geometry::distance(p, cen));
        bx.add(p);
      }
      geo_.centroid[i] = cen;
      geo_.radius[i] = r;
      geo_.box[i] = bx;
    }
    geo_.tri_begin[ni] = uint32_t(geo_.tris.size());
    dead_.assign(ni, 0);
    leaves_.resize(n_);
    for (uint32_t d = 0; d < n_; ++d) {
      Leaf& l = leaves_[d];
      l.faces = fi_.added[d];
      l.faces.insert(l.faces.end(), fi_.deleted[d].begin(), fi_.deleted[d].end());
      for (uint32_t f : l.faces) {
        l.box.add(geo_.box[f]);
        l.max_radius = std::max(l.max_radius, geo_.radius[f]);
      }
    }
  }

  void build_graph() {
    nodes_.resize(2 * n_);
    stamp_.assign(2 * n_, 0);
    pos_.assign(2 * n_, 0);
    for (uint32_t d = 0; d < n_; ++d) seq_.push_back(d), pos_[d] = d;
    for (uint32_t d = 0; d < n_; ++d) {
      Node& v = nodes_[d];
      v.alive = true;
      v.leaves = {d};
      v.box = leaves_[d].box;
      for (uint32_t f : fi_.added[d]) v.add_area += fi_.area[f];
      for (uint32_t f : fi_.deleted[d]) v.del_area += fi_.area[f];
    }
    // Spatial dependences, keyed by (creator, deleter).
    std::unordered_map<uint64_t, uint32_t> index;
    for (uint32_t i = 0; i < fi_.size(); ++i) {
      uint32_t c = fi_.creator[i], d = fi_.deleter[i];
      if (c == kNoDelta || d == kNoDelta) continue;
      uint64_t key = uint64_t(c) << 32 | d;
      auto [it, fresh] = index.try_emplace(key, uint32_t(pairs_.size()));
      if (fresh) {
        Pair p;
        p.a = c;
        p.b = d;
        p.dep_ab = true;
        pairs_.push_back(std::move(p));
      }
      Pair& p = pairs_[it->second];
      p.cancel_area += fi_.area[i];
      p.shared.push_back(i);
    }
    // Transitive reduction: successors in ascending time; one already reachable through
    // an earlier successor is implied.
    std::vector<std::vector<uint32_t>> succ(n_);
    for (uint32_t p = 0; p < pairs_.size(); ++p) succ[pairs_[p].a].push_back(p);
    size_t words = (n_ + 63) / 64;
    std::vector<uint64_t> reach(n_ * words, 0);
    for (size_t a = n_; a-- > 0;) {
      auto& s = succ[a];
      std::sort(s.begin(), s.end(), [&](uint32_t x, uint32_t y) { return pairs_[x].b < pairs_[y].b; });
      uint64_t* ra = &reach[a * words];
      for (uint32_t p : s) {
        uint32_t b = pairs_[p].b;
        if (ra[b / 64] >> (b % 64) & 1) continue;  // implied
        pairs_[p].spatial_edge = true;
        ra[b / 64] |= uint64_t(1) << (b % 64);
        const uint64_t* rb = &reach[size_t(b) * words];
        for (size_t w = 0; w < words; ++w) ra[w] |= rb[w];
      }
    }
    // Temporal edges where no spatial edge joins consecutive deltas.
    for (uint32_t d = 0; d + 1 < n_; ++d) {
      if (index.count(uint64_t(d) << 32 | (d + 1))) continue;
      Pair p;
      p.a = d;
      p.b = d + 1;
      p.temporal = true;
      pairs_.push_back(std::move(p));
    }
    for (uint32_t p = 0; p < pairs_.size(); ++p) {
      Pair& q = pairs_[p];
      nodes_[q.a].adj[q.b] = p;
      nodes_[q.b].adj[q.a] = p;
      init_distance(q);
    }
  }

  // A face one adds and the other deletes is in both: Dx is 0. Otherwise bounds only.
  void init_distance(Pair& q) {
    if (!q.shared.empty()) {
      q.lb = q.ub = 0;
      q.wa = q.wb = q.shared.front();
      q.exact = true;
      return;
    }
    q.lb = geometry::distance(nodes_[q.a].box, nodes_[q.b].box);
    if (!std::isfinite(q.lb)) q.lb = 0;
  }

  bool touches_held(const Pair& p) const {
    return opt_.hold_out_initial && m_ > 2 && (p.a == 0 || p.b == 0);
  }

  uint32_t pair_between(uint32_t u, uint32_t v) {
    auto it = nodes_[u].adj.find(v);
    if (it != nodes_[u].adj.end()) return it->second;
    Pair p;
    p.a = u;
    p.b = v;
    p.temporal = true;
    init_distance(p);
    pairs_.push_back(std::move(p));
    uint32_t id = uint32_t(pairs_.size() - 1);
    nodes_[u].adj[v] = id;
    nodes_[v].adj[u] = id;
    return id;
  }

  double temporal_part(const Pair& p) const {
    const auto& A = nodes_[p.a].leaves;
    const auto& B = nodes_[p.b].leaves;
    size_t i = 0, j = 0;
    uint32_t gap = kNone;
    while (i < A.size() && j < B.size()) {
      uint32_t g = A[i] < B[j] ? B[j] - A[i] : A[i] - B[j];
      gap = std::min(gap, g);
      if (A[i] < B[j]) ++i; else ++j;
    }
    double avg = double(n_) / double(m_);
    double st = double(A.size() + B.size()) / avg;
    double dt = (double(gap) - 1.0) / avg;
    return opt_.weights[0] * st + opt_.weights[1] * dt;
  }

  double spatial_strength(const Pair& p) const {
    const Node& A = nodes_[p.a];
    const Node& B = nodes_[p.b];
    double plus = std::max(0.0, A.add_area + B.add_area - p.cancel_area);
    double minus = std::max(0.0, A.del_area + B.del_area - p.cancel_area);
    double scale = A.add_area + B.add_area + A.del_area + B.del_area;
    double den = std::max(plus, minus);
    if (den <= 1e-12 * scale || den <= 0) return 0;  // both 0 (a delta and its undo)
    return std::abs(plus - minus) / den;
  }

  double cost_with(const Pair& p, double dx) const {
    return temporal_part(p) + opt_.weights[2] * spatial_strength(p) + opt_.weights[3] * dx;
  }

  double current_cost(uint32_t id) {
    Pair& p = pairs_[id];
    if (!p.exact) exact_distance(p);
    return cost_with(p, p.ub);
  }

  void push(uint32_t id) {
    Pair& p = pairs_[id];
    if (!p.alive || !p.graph_edge() || touches_held(p)) return;
    double dx = p.exact ? p.ub : p.lb;
    heap_.push({cost_with(p, dx), id, p.version, uint32_t(m_), p.exact});
  }

  // --- Dx ------------------------------------------------------------------------

  struct Best {
    double d;
    uint32_t wa, wb;
  };

  std::span<const geometry::Triangle> triangles(uint32_t f) const {
    return {geo_.tris.data() + geo_.tri_begin[f], geo_.tris.data() + geo_.tri_begin[f + 1]};
  }
  double face_distance(uint32_t f, uint32_t g) const { return distance::triangles_distance(triangles(f), triangles(g)); }

  const spatial::PointIndex& index(Leaf& leaf) {
    if (!leaf.index) {
      std::vector<Vec3> points;
      points.reserve(leaf.faces.size());
      for (uint32_t f : leaf.faces) points.push_back(geo_.centroid[f]);
      leaf.index = std::make_unique<spatial::PointIndex>(std::move(points), leaf.faces);
    }
    return *leaf.index;
  }

  // Improves `best` with the faces of `leaf` nearer to face f: a face g can beat it only
  // if its centroid is within best + r(f) + the leaf's largest r, a radius that shrinks
  // as exact distances come in.
  void nearer_faces(uint32_t f, bool f_is_a, Leaf& leaf, Best& best) {
    const double slack = geo_.radius[f] + leaf.max_radius;
    auto bound = [&] {
      double r = best.d + slack;
      return std::isfinite(r) ? r * r : std::numeric_limits<double>::max();
    };
    index(leaf).search(geo_.centroid[f], bound(), [&](uint32_t g, double d2) {
      if (dead_[g]) return bound();
      // Centroids this far apart bound the faces' distance from below.
      if (std::sqrt(d2) - geo_.radius[f] - geo_.radius[g] >= best.d) return bound();
      if (geometry::distance(geo_.box[f], geo_.box[g]) >= best.d) return bound();
      if (g == f) {
        best = {0, f, f};
        return -1.0;
      }
      double d = face_distance(f, g);
      if (d < best.d) best = {d, f_is_a ? f : g, f_is_a ? g : f};
      return best.d > 0 ? bound() : -1.0;
    });
  }

  void leaf_distance(uint32_t la, uint32_t lb, Best& best) {
    // Query the larger leaf's tree with each live face of the smaller.
    bool swap = leaves_[la].faces.size() > leaves_[lb].faces.size();
    uint32_t qs = swap ? lb : la, qt = swap ? la : lb;
    const Leaf& small = leaves_[qs];
    Leaf& large = leaves_[qt];
    for (uint32_t f : small.faces) {
      if (dead_[f]) continue;
      if (geometry::distance(geo_.box[f], large.box) >= best.d) continue;
      nearer_faces(f, !swap, large, best);
      if (best.d <= 0) return;
    }
  }

  void exact_distance(Pair& p) {
    Best best{kInf, kNone, kNone};
    if (p.wa != kNone && !dead_[p.wa] && !dead_[p.wb]) best = {p.ub, p.wa, p.wb};
    const Node& A = nodes_[p.a];
    const Node& B = nodes_[p.b];
    if (best.d > 0) {
      std::vector<std::tuple<double, uint32_t, uint32_t>> cand;
      for (uint32_t la : A.leaves) {
        double da = geometry::distance(leaves_[la].box, B.box);
        if (!(da < best.d)) continue;
        for (uint32_t lb : B.leaves) {
          double d = geometry::distance(leaves_[la].box, leaves_[lb].box);
          if (d < best.d) cand.emplace_back(d, la, lb);
        }
      }
      std::sort(cand.begin(), cand.end());
      for (const auto& [d, la, lb] : cand) {
        if (d >= best.d) break;
        leaf_distance(la, lb, best);
        if (best.d <= 0) break;
      }
    }
    if (!std::isfinite(best.d)) best.d = 0;  // a side without faces: nothing is far
    p.lb = p.ub = best.d;
    p.wa = best.wa;
    p.wb = best.wb;
    p.exact = true;
  }

  // --- contraction ---------------------------------------------------------------------

  bool dep(const Pair& p, uint32_t from, uint32_t to) const {
    return p.a == from ? p.dep_ab : (p.b == from ? p.dep_ba : false);
  }

  // Whether a path of spatial edges leads from `from` to `to` other than the direct edge.
  bool other_path(uint32_t from, uint32_t to) {
    if (pos_[from] >= pos_[to]) return false;
    uint32_t limit = pos_[to];
    ++stamp_now_;
    std::vector<uint32_t> stack;
    for (const auto& [c, pid] : nodes_[from].adj) {
      const Pair& q = pairs_[pid];
      if (c != to && q.spatial_edge && dep(q, from, c) && pos_[c] < limit) stack.push_back(c);
    }
    while (!stack.empty()) {
      uint32_t v = stack.back();
      stack.pop_back();
      if (v == to) return true;
      if (stamp_[v] == stamp_now_) continue;
      stamp_[v] = stamp_now_;
      for (const auto& [c, pid] : nodes_[v].adj) {
        const Pair& q = pairs_[pid];
        if (q.spatial_edge && dep(q, v, c) && stamp_[c] != stamp_now_ && pos_[c] <= limit) stack.push_back(c);
      }
    }
    return false;
  }

  // Places merged node w where u and v were: between them, the ancestors of the later one
  // go before w, everything else after (valid because no other path joins u and v).
  void reorder(uint32_t u, uint32_t v, uint32_t w) {
    uint32_t x = pos_[u] < pos_[v] ? u : v, y = x == u ? v : u;
    uint32_t lo = pos_[x], hi = pos_[y];
    ++stamp_now_;
    std::vector<uint32_t> stack{y};
    while (!stack.empty()) {
      uint32_t a = stack.back();
      stack.pop_back();
      for (const auto& [c, pid] : nodes_[a].adj) {
        const Pair& q = pairs_[pid];
        if (q.spatial_edge && dep(q, c, a) && pos_[c] > lo && pos_[c] < hi && stamp_[c] != stamp_now_) {
          stamp_[c] = stamp_now_;
          stack.push_back(c);
        }
      }
    }
    std::vector<uint32_t> before, after;
    for (uint32_t i = lo + 1; i < hi; ++i) (stamp_[seq_[i]] == stamp_now_ ? before : after).push_back(seq_[i]);
    std::vector<uint32_t> seg = std::move(before);
    seg.push_back(w);
    seg.insert(seg.end(), after.begin(), after.end());
    seq_.erase(seq_.begin() + lo, seq_.begin() + hi + 1);
    seq_.insert(seq_.begin() + lo, seg.begin(), seg.end());
    for (size_t i = lo; i < seq_.size(); ++i) pos_[seq_[i]] = uint32_t(i);
  }

  bool contractible(uint32_t id) {
    const Pair& p = pairs_[id];
    if (p.dep_ab) return !other_path(p.a, p.b);
    if (p.dep_ba) return !other_path(p.b, p.a);
    return !other_path(p.a, p.b) && !other_path(p.b, p.a);
  }

  void contract(uint32_t id, double cost, Summary& s) {
    Pair& p = pairs_[id];
    uint32_t u = p.a, v = p.b;
    bool u_first = p.dep_ab ? true : p.dep_ba ? false : nodes_[u].leaves.front() < nodes_[v].leaves.front();
    uint32_t first = u_first ? u : v, second = u_first ? v : u;
    uint32_t w = uint32_t(n_ + s.merges.size());
    s.merges.push_back({first, second, cost});
    reorder(u, v, w);

    for (uint32_t f : p.shared) dead_[f] = 1;
    Node& A = nodes_[u];
    Node& B = nodes_[v];
    Node& W = nodes_[w];
    W.alive = true;
    W.leaves.resize(A.leaves.size() + B.leaves.size());
    std::merge(A.leaves.begin(), A.leaves.end(), B.leaves.begin(), B.leaves.end(), W.leaves.begin());
    W.add_area = std::max(0.0, A.add_area + B.add_area - p.cancel_area);
    W.del_area = std::max(0.0, A.del_area + B.del_area - p.cancel_area);
    W.box = A.box;
    W.box.add(B.box);
    p.alive = false;

    // Combine the pairs of u and v with each neighbour c into one pair w-c.
    std::unordered_map<uint32_t, uint32_t> combined;
    for (uint32_t x : {u, v}) {
      for (const auto& [c, pid] : nodes_[x].adj) {
        if (c == u || c == v) continue;
        Pair& old = pairs_[pid];
        old.alive = false;
        auto [it, fresh] = combined.try_emplace(c, uint32_t(pairs_.size()));
        if (fresh) {
          Pair np;
          np.a = w;
          np.b = c;
          np.lb = kInf;
          np.exact = true;  // until a part is not
          pairs_.push_back(std::move(np));
        }
        Pair& np = pairs_[it->second];
        Pair& o = pairs_[pid];  // pairs_ may have grown
        np.dep_ab |= dep(o, x, c);
        np.dep_ba |= dep(o, c, x);
        np.spatial_edge |= o.spatial_edge;
        np.temporal |= o.temporal;
        np.cancel_area += o.cancel_area;
        if (np.shared.size() < o.shared.size()) std::swap(np.shared, o.shared);
        np.shared.insert(np.shared.end(), o.shared.begin(), o.shared.end());
        std::vector<uint32_t>().swap(o.shared);
        // Dx of this part: exact if its witnesses are still live.
        bool live = o.wa != kNone && !dead_[o.wa] && !dead_[o.wb];
        if (live && o.ub < np.ub) {
          np.ub = o.ub;
          np.wa = o.a == x ? o.wa : o.wb;
          np.wb = o.a == x ? o.wb : o.wa;
        }
        bool part_exact = o.exact && live;
        np.lb = std::min(np.lb, o.exact ? o.ub : o.lb);
        if (!part_exact) np.exact = false;
      }
    }
    // A neighbour of only one of u, v: the other's part is unknown.
    for (auto& [c, pid] : combined) {
      Pair& np = pairs_[pid];
      bool in_u = A.adj.count(c), in_v = B.adj.count(c);
      if (!(in_u && in_v)) {
        const Node& other = in_u ? B : A;
        double lb = geometry::distance(other.box, nodes_[c].box);
        if (!std::isfinite(lb)) lb = 0;
        np.lb = std::min(np.lb, lb);
        np.exact = false;
      }
      if (!np.shared.empty()) {  // a face in both: distance 0
        np.lb = np.ub = 0;
        np.exact = true;
        // witness: the shared face is live in both as long as the pair is not merged
        np.wa = np.wb = np.shared.front();
      } else if (np.ub <= np.lb) {
        np.lb = np.ub;
        np.exact = true;
      }
      if (!np.exact && !std::isfinite(np.lb)) np.lb = 0;
    }
    for (uint32_t x : {u, v})
      for (const auto& [c, pid] : nodes_[x].adj) nodes_[c].adj.erase(x);
    A.alive = B.alive = false;
    std::unordered_map<uint32_t, uint32_t>().swap(A.adj);
    std::unordered_map<uint32_t, uint32_t>().swap(B.adj);
    std::vector<uint32_t>().swap(A.leaves);
    std::vector<uint32_t>().swap(B.leaves);
    --m_;
    for (auto& [c, pid] : combined) {
      W.adj[c] = pid;
      nodes_[c].adj[w] = pid;
    }
    for (auto& [c, pid] : combined) push(pid);
  }
};

}  // namespace

Summary summarize(const std::vector<Delta>& deltas, const FaceInstances& faces, const SummaryOptions& options) {
  if (faces.added.size() != deltas.size()) throw std::invalid_argument("depgraph: faces resolved from other deltas");
  Contractor c(deltas, faces, options);
  return c.run();
}

Summary summarize(const std::vector<Delta>& deltas, const SummaryOptions& options) {
  return summarize(deltas, resolve_faces(deltas), options);
}

}  // namespace mvcs::core::depgraph
