#include "core/distance/SnapshotDistance.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>

namespace mvcs::core::distance {
namespace {

using geometry::distance;
using Fixed = int64_t;

Fixed fixed(double x) { return std::llround(x * kTermUnit); }

// A label whose face differs from one snapshot of a sequence to the next: its face in the
// next (or kUnmatched where the label is gone), and whether any term reads it differently
// (or only its index moved).
struct Change {
  uint32_t label;
  int32_t face;
  bool reads_differently;
};
using Changes = std::vector<Change>;

// Whether face p of g and face q of h read the same to every term: position, normal,
// valence and the labels of their neighbours.
bool same_face(const LabelledGraph& g, uint32_t p, const LabelledGraph& h, uint32_t q, std::vector<uint32_t>& x,
               std::vector<uint32_t>& y) {
  const MeshGraph &a = *g.graph, &b = *h.graph;
  if (a.face_centroids[p] != b.face_centroids[q] || a.face_normals[p] != b.face_normals[q] ||
      a.face_valence(p) != b.face_valence(q))
    return false;
  auto np = a.neighbors_of_face(p), nq = b.neighbors_of_face(q);
  if (np.size() != nq.size()) return false;
  x.clear();
  y.clear();
  for (uint32_t n : np) x.push_back((*g.labels)[n]);
  for (uint32_t n : nq) y.push_back((*h.labels)[n]);
  std::sort(x.begin(), x.end());
  std::sort(y.begin(), y.end());
  return x == y;
}

// changes[s][j]: from snapshot j-1 to snapshot j of sequence s (changes[s][0] empty).
std::vector<std::vector<Changes>> sequence_changes(const std::vector<std::vector<LabelledGraph>>& sequences,
                                                   uint32_t label_count) {
  std::vector<std::vector<Changes>> out(sequences.size());
  std::vector<int32_t> face(label_count, kUnmatched);  // label -> face in the previous snapshot
  std::vector<uint32_t> seen(label_count, 0);
  std::vector<uint32_t> x, y;
  uint32_t stamp = 0;
  for (size_t s = 0; s < sequences.size(); ++s) {
    const auto& seq = sequences[s];
    out[s].resize(seq.size());
    for (size_t j = 0; j < seq.size(); ++j) {
      ++stamp;
      const auto& labels = *seq[j].labels;
      for (uint32_t q = 0; q < labels.size(); ++q) {
        const uint32_t l = labels[q];
        if (l >= label_count) throw std::invalid_argument("snapshot_distances: label " + std::to_string(l) + " out of range");
        if (seen[l] == stamp) throw std::invalid_argument("snapshot_distances: label " + std::to_string(l) + " twice in a snapshot");
        seen[l] = stamp;
        if (!j) continue;
        if (face[l] == kUnmatched || !same_face(seq[j - 1], uint32_t(face[l]), seq[j], q, x, y))
          out[s][j].push_back({l, int32_t(q), true});
        else if (face[l] != int32_t(q))
          out[s][j].push_back({l, int32_t(q), false});
      }
      if (j)
        for (uint32_t l : *seq[j - 1].labels)
          if (seen[l] != stamp) {
            out[s][j].push_back({l, kUnmatched, true});
            face[l] = kUnmatched;
          }
      for (uint32_t q = 0; q < labels.size(); ++q) face[labels[q]] = int32_t(q);
    }
    if (!seq.empty())
      for (uint32_t l : *seq.back().labels) face[l] = kUnmatched;
  }
  return out;
}

constexpr uint32_t kShared = UINT32_MAX;

// The one sequence each label appears in, or kShared.
std::vector<uint32_t> label_owners(const std::vector<std::vector<LabelledGraph>>& sequences, uint32_t label_count) {
  std::vector<uint32_t> owner(label_count, kShared - 1);  // kShared - 1: seen nowhere yet
  for (uint32_t s = 0; s < sequences.size(); ++s)
    for (const auto& g : sequences[s])
      for (uint32_t l : *g.labels) owner[l] = owner[l] == kShared - 1 || owner[l] == s ? s : kShared;
  return owner;
}

// The terms, in fixed point.
struct Terms {
  const SnapshotDistanceOptions& o;

  // A label's face term: unmatched (on one side) or matched (fa of a to fb of b).
  Fixed node(const MeshGraph& a, int32_t fa, const MeshGraph& b, int32_t fb) const {
    if (fa == kUnmatched && fb == kUnmatched) return 0;
    if (fa == kUnmatched || fb == kUnmatched) return fixed(o.terms.unmatched_weight * kUnmatchedCost);
    return fixed(o.terms.geometric_weight *
                 (position_term(distance(a.face_centroids[fa], b.face_centroids[fb]) * o.scale) +
                  normal_term(a.face_normals[fa], b.face_normals[fb], o.terms.absolute_normals)));
  }
  // Adjacent faces f, n of g (labels `labels`) against the other side h (faces by label
  // in `in_h`): eq. 4.3's term.
  Fixed pair(const MeshGraph& g, const std::vector<uint32_t>& labels, uint32_t f, uint32_t n, const MeshGraph& h,
             const std::vector<int32_t>& in_h) const {
    const int32_t pf = in_h[labels[f]], pn = in_h[labels[n]];
    double cost = 1;
    if (pf != kUnmatched && pn != kUnmatched && sorted_contains(h.neighbors_of_face(uint32_t(pf)), uint32_t(pn)))
      cost = adjacency_weight(distance(g.face_centroids[f], g.face_centroids[n]),
                              distance(h.face_centroids[pf], h.face_centroids[pn]));
    return fixed(o.terms.adjacency_weight * cost / double(g.face_valence(f) + g.face_valence(n)));
  }
  // The same with no partner on the other side.
  Fixed lone_pair(const MeshGraph& g, uint32_t f, uint32_t n) const {
    return fixed(o.terms.adjacency_weight * 1.0 / double(g.face_valence(f) + g.face_valence(n)));
  }

  // The terms of snapshot g that no snapshot of another sequence can change: the faces
  // of labels only g's sequence has (unmatched there) and their adjacent pairs.
  Fixed own(const LabelledGraph& g, const std::vector<uint32_t>& owner) const {
    Fixed sum = 0;
    const auto& labels = *g.labels;
    for (uint32_t f = 0; f < g.graph->face_count(); ++f) {
      const bool local = owner[labels[f]] != kShared;
      if (local) sum += fixed(o.terms.unmatched_weight * kUnmatchedCost);
      for (uint32_t n : g.graph->neighbors_of_face(f))
        if (n > f && (local || owner[labels[n]] != kShared)) sum += lone_pair(*g.graph, f, n);
    }
    return sum;
  }
};

// One row of the matrix: snapshot a against a moving snapshot b. Against another
// sequence only the terms of shared labels are summed (`shared_only`; the rest is
// Terms::own of each side).
class Row {
 public:
  Row(const LabelledGraph& a, uint32_t label_count, const std::vector<uint32_t>& owner, const Terms& terms)
      : a_(a), owner_(owner), t_(terms), in_a_(label_count, kUnmatched), in_b_(label_count, kUnmatched),
        stamp_(label_count, 0) {
    for (uint32_t f = 0; f < a.labels->size(); ++f) in_a_[(*a.labels)[f]] = int32_t(f);
  }

  // Makes b the other snapshot and returns the sum.
  Fixed start(const LabelledGraph& b, bool shared_only) {
    if (b_.labels)
      for (uint32_t l : *b_.labels) in_b_[l] = kUnmatched;
    b_ = b;
    shared_only_ = shared_only;
    for (uint32_t f = 0; f < b.labels->size(); ++f) in_b_[(*b.labels)[f]] = int32_t(f);
    Fixed sum = 0;
    const MeshGraph &ga = *a_.graph, &gb = *b_.graph;
    const auto &la = *a_.labels, &lb = *b_.labels;
    for (uint32_t f = 0; f < ga.face_count(); ++f) {
      if (!counted(la[f])) continue;
      sum += t_.node(ga, int32_t(f), gb, in_b_[la[f]]);
      for (uint32_t n : ga.neighbors_of_face(f))
        if (n > f && counted(la[n])) sum += t_.pair(ga, la, f, n, gb, in_b_);
    }
    for (uint32_t f = 0; f < gb.face_count(); ++f) {
      if (!counted(lb[f])) continue;
      if (in_a_[lb[f]] == kUnmatched) sum += t_.node(ga, kUnmatched, gb, int32_t(f));
      for (uint32_t n : gb.neighbors_of_face(f))
        if (n > f && counted(lb[n])) sum += t_.pair(gb, lb, f, n, ga, in_a_);
    }
    return sum;
  }

  // Moves b one snapshot on (`next`, `changes` from the current b to it); returns the
  // change of the sum.
  Fixed step(const LabelledGraph& next, const Changes& changes) {
    ++now_;
    for (const Change& c : changes)
      if (c.reads_differently) stamp_[c.label] = now_;
    Fixed delta = -touched(changes);
    b_ = next;
    for (const Change& c : changes) in_b_[c.label] = c.face;
    delta += touched(changes);
    return delta;
  }

 private:
  bool counted(uint32_t label) const { return !shared_only_ || owner_[label] == kShared; }

  // The counted terms that read any of the changed labels: their nodes, and the adjacent
  // pairs (on either side) they are in, each pair once.
  Fixed touched(const Changes& changes) const {
    Fixed sum = 0;
    const MeshGraph &ga = *a_.graph, &gb = *b_.graph;
    const auto &la = *a_.labels, &lb = *b_.labels;
    for (const Change& c : changes) {
      const uint32_t l = c.label;
      if (!c.reads_differently || !counted(l)) continue;
      const int32_t fa = in_a_[l], fb = in_b_[l];
      sum += t_.node(ga, fa, gb, fb);
      auto once = [&](uint32_t other) { return counted(other) && (stamp_[other] != now_ || other > l); };
      if (fa != kUnmatched)
        for (uint32_t n : ga.neighbors_of_face(uint32_t(fa)))
          if (once(la[n])) sum += t_.pair(ga, la, uint32_t(fa), n, gb, in_b_);
      if (fb != kUnmatched)
        for (uint32_t n : gb.neighbors_of_face(uint32_t(fb)))
          if (once(lb[n])) sum += t_.pair(gb, lb, uint32_t(fb), n, ga, in_a_);
    }
    return sum;
  }

  LabelledGraph a_, b_;
  const std::vector<uint32_t>& owner_;
  const Terms& t_;
  bool shared_only_ = false;
  std::vector<int32_t> in_a_, in_b_;  // label -> face of a, of b (or kUnmatched)
  std::vector<uint32_t> stamp_;       // label -> the step that changed it last
  uint32_t now_ = 0;
};

}  // namespace

std::vector<double> snapshot_distances(const std::vector<std::vector<LabelledGraph>>& sequences, uint32_t label_count,
                                       const SnapshotDistanceOptions& o, const std::function<void(size_t)>& rows_done) {
  const auto changes = sequence_changes(sequences, label_count);
  std::vector<std::pair<size_t, size_t>> rows;  // (sequence, index) of each row
  std::vector<size_t> first{0};
  for (size_t s = 0; s < sequences.size(); ++s) {
    for (size_t j = 0; j < sequences[s].size(); ++j) rows.emplace_back(s, j);
    first.push_back(first.back() + sequences[s].size());
  }
  const size_t n = rows.size();
  const std::vector<uint32_t> owner = label_owners(sequences, label_count);
  const Terms terms{o};
  std::vector<std::vector<Fixed>> own(sequences.size());
  for (size_t s = 0; s < sequences.size(); ++s)
    for (const auto& g : sequences[s]) own[s].push_back(terms.own(g, owner));
  std::vector<double> d(n * n, 0.0);
  auto put = [&](size_t r, const LabelledGraph& a, size_t t, size_t j, Fixed sum) {
    const double count = double(a.graph->face_count() + sequences[t][j].graph->face_count());
    const size_t c = first[t] + j;
    d[r * n + c] = d[c * n + r] = count > 0 ? double(sum) / kTermUnit / count : 0;
  };
  // Rows in blocks of consecutive snapshots of one sequence, which walk every later
  // sequence in step: each snapshot's data is read by the whole block while it is in
  // cache (the graphs of long workflows are far larger than the caches).
  constexpr size_t kBlock = 16;
  std::vector<size_t> blocks;  // first row of each block
  for (size_t s = 0; s < sequences.size(); ++s)
    for (size_t i = 0; i < sequences[s].size(); i += kBlock) blocks.push_back(first[s] + i);
  std::atomic<size_t> next{0}, done{0};
  auto work = [&](bool caller) {
    for (size_t b; (b = next.fetch_add(1)) < blocks.size();) {
      const size_t s = rows[blocks[b]].first, r0 = blocks[b], r1 = std::min(r0 + kBlock, first[s + 1]);
      std::vector<Row> block;
      block.reserve(r1 - r0);
      for (size_t r = r0; r < r1; ++r) block.emplace_back(sequences[s][rows[r].second], label_count, owner, terms);
      // The rest of each row's own sequence, in full where labels are its own.
      for (size_t r = r0; r < r1; ++r) {
        const auto& seq = sequences[s];
        const size_t i = rows[r].second;
        if (i + 1 >= seq.size()) continue;
        Fixed sum = block[r - r0].start(seq[i + 1], false);
        for (size_t j = i + 1;; ++j) {
          put(r, seq[i], s, j, sum);
          if (j + 1 == seq.size()) break;
          sum += block[r - r0].step(seq[j + 1], changes[s][j + 1]);
        }
      }
      // Every later sequence: shared labels only, the rest is each side's own terms.
      std::vector<Fixed> sums(r1 - r0);
      for (size_t t = s + 1; t < sequences.size(); ++t) {
        const auto& seq = sequences[t];
        if (seq.empty()) continue;
        for (size_t r = r0; r < r1; ++r) sums[r - r0] = block[r - r0].start(seq[0], true);
        for (size_t j = 0;; ++j) {
          for (size_t r = r0; r < r1; ++r) {
            const size_t i = rows[r].second;
            put(r, sequences[s][i], t, j, sums[r - r0] + own[s][i] + own[t][j]);
          }
          if (j + 1 == seq.size()) break;
          for (size_t r = r0; r < r1; ++r) sums[r - r0] += block[r - r0].step(seq[j + 1], changes[t][j + 1]);
        }
      }
      const size_t rows_now = done.fetch_add(r1 - r0) + (r1 - r0);
      if (caller && rows_done) rows_done(rows_now);
    }
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < std::max(1u, o.threads); ++t) pool.emplace_back(work, false);
  work(true);
  pool.clear();
  if (rows_done) rows_done(n);
  return d;
}

}  // namespace mvcs::core::distance
