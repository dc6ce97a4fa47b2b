#include "core/crosscomp/CrossComp.h"

#include <algorithm>
#include <atomic>
#include <iterator>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "core/UnionFind.h"
#include "core/crosscomp/TimelineAlignment.h"

namespace mvcs::core::crosscomp {
namespace {

using distance::kUnmatched;
using distance::MeshGraph;

// Runs job(i) for i in [0, n) on `threads` threads, each taking the next i.
template <class Job>
void parallel_for(size_t n, unsigned threads, const Job& job) {
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < n;) job(i);
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < std::max(1u, threads); ++t) pool.emplace_back(work);
  work();
}

// A snapshot's faces sorted by label, for pairing two snapshots by a merge.
std::vector<std::pair<uint32_t, uint32_t>> by_label(const std::vector<uint32_t>& labels) {
  std::vector<std::pair<uint32_t, uint32_t>> out(labels.size());
  for (uint32_t f = 0; f < labels.size(); ++f) out[f] = {labels[f], f};
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

std::vector<std::vector<int32_t>> intra_steps(const Workflow& w, const CrossCompOptions& o) {
  std::vector<std::vector<int32_t>> steps(w.snapshots.size());
  for (size_t s = 1; s < w.snapshots.size(); ++s) {
    const Mesh *prev = w.snapshots[s - 1], *cur = w.snapshots[s];
    if (prev == cur) {
      steps[s].resize(cur->face_count());
      for (size_t f = 0; f < steps[s].size(); ++f) steps[s][f] = static_cast<int32_t>(f);
      continue;
    }
    steps[s] = matching::match_meshes(*prev, *cur, o.intra).face_b_to_a;
  }
  return steps;
}

std::vector<int32_t> inter_final(const Workflow& reference, const Workflow& w, const CrossCompOptions& o) {
  return matching::match_meshes(*reference.snapshots.back(), *w.snapshots.back(), o.inter).face_b_to_a;
}

std::vector<AlignedMatch> inter_aligned(const Workflow& reference, const std::vector<std::vector<int32_t>>& reference_steps,
                                        const Workflow& w, const std::vector<std::vector<int32_t>>& steps,
                                        const CrossCompOptions& o) {
  auto shapes = [](const Workflow& wf) {
    std::vector<ShapeSignature> out;
    for (size_t s = 0; s < wf.snapshots.size(); ++s)
      out.push_back(s && wf.snapshots[s] == wf.snapshots[s - 1] ? out.back() : shape_signature(*wf.snapshots[s]));
    return out;
  };
  auto creates = [](const std::vector<std::vector<int32_t>>& st, size_t s) {
    return s == 0 || std::find(st[s].begin(), st[s].end(), kUnmatched) != st[s].end();
  };
  const std::vector<size_t> partner = align_shapes(shapes(reference), shapes(w));
  std::vector<AlignedMatch> out;
  bool pending = false;  // either side created faces since the last match
  for (size_t i = 0, seen = 0; i < partner.size(); ++i) {
    pending = pending || creates(reference_steps, i);
    for (; seen <= partner[i]; ++seen) pending = pending || creates(steps, seen);
    // The finals are matched by inter_final.
    if (!pending || (i + 1 == partner.size() && partner[i] + 1 == w.snapshots.size())) continue;
    out.push_back({i, partner[i], matching::match_meshes(*reference.snapshots[i], *w.snapshots[partner[i]], o.inter).face_b_to_a});
    pending = false;
  }
  return out;
}

namespace {

// hashes[w][s]: face_position_hashes of snapshot s of workflow w (an unchanged snapshot
// shares its predecessor's, left empty).
using PositionHashes = std::vector<std::vector<std::vector<uint64_t>>>;

PositionHashes position_hashes(const std::vector<Workflow>& workflows, unsigned threads) {
  PositionHashes out(workflows.size());
  std::vector<std::pair<size_t, size_t>> jobs;
  for (size_t w = 0; w < workflows.size(); ++w) {
    const auto& snaps = workflows[w].snapshots;
    out[w].resize(snaps.size());
    for (size_t s = 0; s < snaps.size(); ++s)
      if (s == 0 || snaps[s] != snaps[s - 1]) jobs.emplace_back(w, s);
  }
  parallel_for(jobs.size(), threads, [&](size_t j) {
    auto [w, s] = jobs[j];
    out[w][s] = matching::face_position_hashes(distance::build_mesh_graph(*workflows[w].snapshots[s]));
  });
  return out;
}

// Local labels, numbered across all workflows: a face's label is its predecessor's, or
// where the intra-correspondence has none, the label of the latest face of the workflow
// at exactly its position that no face of this snapshot carries (an undo brings back the
// faces it restores, not new ones), or else a new one.
uint32_t local_labels(const std::vector<Workflow>& workflows, const Correspondences& c, const PositionHashes& hashes,
                      Labels& out) {
  out.label.resize(workflows.size());
  uint32_t next = 0;
  std::vector<uint32_t> in_snapshot;  // label -> the last snapshot (+1) that carries it
  for (size_t w = 0; w < workflows.size(); ++w) {
    const auto& snaps = workflows[w].snapshots;
    auto& lab = out.label[w];
    lab.resize(snaps.size());
    std::unordered_map<uint64_t, uint32_t> latest;  // position hash -> label
    for (size_t s = 0; s < snaps.size(); ++s) {
      lab[s].assign(snaps[s]->face_count(), UINT32_MAX);
      const bool same = s && snaps[s] == snaps[s - 1];
      for (size_t f = 0; f < lab[s].size(); ++f) {
        int32_t p = s ? c.steps[w][s][f] : kUnmatched;
        if (p != kUnmatched) lab[s][f] = lab[s - 1][static_cast<size_t>(p)];
        if (lab[s][f] != UINT32_MAX) in_snapshot[lab[s][f]] = static_cast<uint32_t>(s + 1);
      }
      for (size_t f = 0; f < lab[s].size(); ++f) {
        if (lab[s][f] != UINT32_MAX) continue;
        auto it = same ? latest.end() : latest.find(hashes[w][s][f]);
        if (it != latest.end() && in_snapshot[it->second] != s + 1) lab[s][f] = it->second;
        else {
          lab[s][f] = next++;
          in_snapshot.push_back(0);
        }
        in_snapshot[lab[s][f]] = static_cast<uint32_t>(s + 1);
      }
      if (!same)
        for (size_t f = 0; f < lab[s].size(); ++f) latest[hashes[w][s][f]] = lab[s][f];
    }
  }
  return next;
}

// Joins the labels of faces at bit-identical positions in two workflows (the first
// label each workflow has at a position).
void unite_identical(const Labels& labels, const PositionHashes& hashes, UnionFind& sets) {
  std::unordered_map<uint64_t, std::vector<uint32_t>> at_position;  // hash -> first label per workflow (or UINT32_MAX)
  for (size_t w = 0; w < hashes.size(); ++w)
    for (size_t s = 0; s < hashes[w].size(); ++s)
      for (size_t f = 0; f < hashes[w][s].size(); ++f) {
        auto& firsts = at_position[hashes[w][s][f]];
        if (firsts.empty()) firsts.assign(hashes.size(), UINT32_MAX);
        if (firsts[w] == UINT32_MAX) firsts[w] = labels.label[w][s][f];
      }
  for (const auto& [hash, firsts] : at_position) {
    uint32_t first = UINT32_MAX;
    for (uint32_t l : firsts)
      if (l != UINT32_MAX) {
        if (first == UINT32_MAX) first = l;
        else sets.unite(first, l);
      }
  }
}

// Joins the labels of the matches along the way, in order, unless the two sets hold
// labels of one workflow (a face is one face of the task, never two).
void unite_aligned(const Correspondences& c, const Labels& labels, const std::vector<uint32_t>& owner,
                   UnionFind& sets) {
  std::vector<std::vector<uint32_t>> members(owner.size());  // root -> its workflows, sorted
  for (uint32_t l = 0; l < owner.size(); ++l) {
    auto& m = members[sets.find(l)];
    if (std::find(m.begin(), m.end(), owner[l]) == m.end()) m.insert(std::upper_bound(m.begin(), m.end(), owner[l]), owner[l]);
  }
  std::vector<uint32_t> both;
  for (size_t w = 1; w < c.aligned.size(); ++w)
    for (const AlignedMatch& match : c.aligned[w]) {
      const auto& ref = labels.label[0][match.reference_snapshot];
      const auto& own = labels.label[w][match.snapshot];
      for (size_t f = 0; f < match.face_to_reference.size(); ++f) {
        if (match.face_to_reference[f] == kUnmatched) continue;
        uint32_t x = sets.find(ref[static_cast<size_t>(match.face_to_reference[f])]), y = sets.find(own[f]);
        if (x == y) continue;
        both.clear();
        std::set_intersection(members[x].begin(), members[x].end(), members[y].begin(), members[y].end(),
                              std::back_inserter(both));
        if (!both.empty()) continue;
        sets.unite(x, y);
        uint32_t root = sets.find(x), other = root == x ? y : x;
        std::vector<uint32_t> joined;
        std::merge(members[x].begin(), members[x].end(), members[y].begin(), members[y].end(),
                   std::back_inserter(joined));
        members[root] = std::move(joined);
        members[other].clear();
      }
    }
}

}  // namespace

Labels label_faces(const std::vector<Workflow>& workflows, const Correspondences& c, unsigned threads) {
  Labels out;
  const PositionHashes hashes = position_hashes(workflows, threads);
  const uint32_t next = local_labels(workflows, c, hashes, out);
  std::vector<uint32_t> owner(next);  // the workflow a local label belongs to
  for (size_t w = 0; w < workflows.size(); ++w)
    for (const auto& snap : out.label[w])
      for (uint32_t l : snap) owner[l] = static_cast<uint32_t>(w);
  UnionFind sets(next);
  // Inter-correspondence of the finals.
  for (size_t w = 1; w < workflows.size(); ++w) {
    const auto& ref_final = out.label[0].back();
    const auto& fin = out.label[w].back();
    for (size_t f = 0; f < fin.size(); ++f)
      if (c.finals[w][f] != kUnmatched) sets.unite(ref_final[static_cast<size_t>(c.finals[w][f])], fin[f]);
  }
  unite_identical(out, hashes, sets);
  unite_aligned(c, out, owner, sets);
  // Dense ids: sets spanning two or more workflows first, in order of their roots.
  std::vector<uint32_t> span(next, UINT32_MAX);  // root -> its first owner, or UINT32_MAX - 1 for several
  for (uint32_t l = 0; l < next; ++l) {
    uint32_t r = sets.find(l);
    if (span[r] == UINT32_MAX) span[r] = owner[l];
    else if (span[r] != owner[l]) span[r] = UINT32_MAX - 1;
  }
  std::vector<uint32_t> id(next, UINT32_MAX);
  for (int pass = 0; pass < 2; ++pass)
    for (uint32_t l = 0; l < next; ++l) {
      uint32_t r = sets.find(l);
      bool shared = span[r] == UINT32_MAX - 1;
      if (r != l || shared != (pass == 0)) continue;
      id[r] = static_cast<uint32_t>(out.global + out.local);
      (shared ? out.global : out.local)++;
    }
  for (auto& wf : out.label)
    for (auto& snap : wf)
      for (uint32_t& l : snap) l = id[sets.find(l)];
  return out;
}

std::vector<double> distance_matrix(const std::vector<Workflow>& workflows, const Labels& labels,
                                    const CrossCompOptions& o) {
  std::vector<const Mesh*> meshes;
  std::vector<const std::vector<uint32_t>*> mesh_labels;
  for (size_t w = 0; w < workflows.size(); ++w)
    for (size_t s = 0; s < workflows[w].snapshots.size(); ++s) {
      meshes.push_back(workflows[w].snapshots[s]);
      mesh_labels.push_back(&labels.label[w][s]);
    }
  const size_t n = meshes.size();
  std::vector<MeshGraph> graphs(n);
  std::vector<std::vector<std::pair<uint32_t, uint32_t>>> sorted(n);
  parallel_for(n, o.threads, [&](size_t i) {
    graphs[i] = distance::build_mesh_graph(*meshes[i]);
    sorted[i] = by_label(*mesh_labels[i]);
  });
  std::vector<double> d(n * n, 0.0);
  parallel_for(n, o.threads, [&](size_t i) {
    distance::Correspondence c;
    for (size_t j = i + 1; j < n; ++j) {
      const size_t fa = graphs[i].face_count(), fb = graphs[j].face_count();
      if (fa + fb == 0) continue;
      c.face_a_to_b.assign(fa, kUnmatched);
      c.face_b_to_a.assign(fb, kUnmatched);
      // Pair faces with equal labels (runs of one label, which unions across workflows
      // can make, pair up in face order).
      const auto &x = sorted[i], &y = sorted[j];
      for (size_t p = 0, q = 0; p < x.size() && q < y.size();) {
        if (x[p].first < y[q].first) ++p;
        else if (y[q].first < x[p].first) ++q;
        else {
          c.face_a_to_b[x[p].second] = static_cast<int32_t>(y[q].second);
          c.face_b_to_a[y[q].second] = static_cast<int32_t>(x[p].second);
          ++p;
          ++q;
        }
      }
      double v = distance::edit_cost(graphs[i], graphs[j], c, o.distance).total / static_cast<double>(fa + fb);
      d[i * n + j] = d[j * n + i] = v;
    }
  });
  return d;
}

size_t Comparison::workflow_of(size_t row) const {
  return static_cast<size_t>(std::upper_bound(first.begin(), first.end(), row) - first.begin()) - 1;
}

std::vector<size_t> Comparison::scrub(size_t from, size_t to) const {
  const size_t n = first[from + 1] - first[from], m = first[to + 1] - first[to];
  std::vector<size_t> rows(n);
  if (from == to) {
    for (size_t i = 0; i < n; ++i) rows[i] = first[from] + i;
    return rows;
  }
  std::vector<double> cost(n * m);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < m; ++j) cost[i * m + j] = at(first[from] + i, first[to] + j);
  std::vector<size_t> partner = align_timelines(cost, n, m);
  for (size_t i = 0; i < n; ++i) rows[i] = first[to] + partner[i];
  return rows;
}

size_t Comparison::closest(size_t i, size_t w) const {
  const size_t from = workflow_of(i);
  return scrub(from, w)[i - first[from]];
}

std::vector<double> Comparison::closest_distances(size_t w, size_t to) const {
  std::vector<size_t> rows = scrub(w, to);
  std::vector<double> out;
  for (size_t i = first[w]; i < first[w + 1]; ++i) out.push_back(at(i, rows[i - first[w]]));
  return out;
}

std::vector<size_t> Comparison::spikes(size_t w, size_t to, size_t count) const {
  auto c = closest_distances(w, to);
  std::vector<size_t> peaks;
  for (size_t s = 0; s < c.size(); ++s)
    if (c[s] > 0 && (s == 0 || c[s] >= c[s - 1]) && (s + 1 == c.size() || c[s] > c[s + 1])) peaks.push_back(s);
  std::stable_sort(peaks.begin(), peaks.end(), [&](size_t x, size_t y) { return c[x] > c[y]; });
  if (peaks.size() > count) peaks.resize(count);
  return peaks;
}

Comparison compare_workflows(const std::vector<Workflow>& workflows, const CrossCompOptions& o) {
  if (workflows.empty()) throw std::invalid_argument("compare_workflows: no workflows");
  for (const auto& w : workflows)
    if (w.snapshots.empty()) throw std::invalid_argument("compare_workflows: a workflow without snapshots");
  const size_t k = workflows.size();
  Correspondences cor;
  cor.steps.resize(k);
  cor.finals.resize(k);
  cor.aligned.resize(k);
  // Jobs: each workflow's steps, and each final against the reference's.
  parallel_for(2 * k, o.threads, [&](size_t job) {
    if (job < k) cor.steps[job] = intra_steps(workflows[job], o);
    else if (job > k) cor.finals[job - k] = inter_final(workflows[0], workflows[job - k], o);
  });
  if (o.align_timelines)
    parallel_for(k - 1, o.threads, [&](size_t job) {
      cor.aligned[job + 1] = inter_aligned(workflows[0], cor.steps[0], workflows[job + 1], cor.steps[job + 1], o);
    });
  Comparison c;
  c.labels = label_faces(workflows, cor, o.threads);
  c.first.push_back(0);
  for (const auto& w : workflows) c.first.push_back(c.first.back() + w.snapshots.size());
  c.distance = distance_matrix(workflows, c.labels, o);
  return c;
}

}  // namespace mvcs::core::crosscomp
