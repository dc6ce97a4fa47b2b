#include "core/crosscomp/CrossComp.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "core/UnionFind.h"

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

Labels label_faces(const std::vector<Workflow>& workflows, const std::vector<std::vector<std::vector<int32_t>>>& steps,
                   const std::vector<std::vector<int32_t>>& finals) {
  // Local labels first, numbered across all workflows (workflow w's from base[w]).
  Labels out;
  out.label.resize(workflows.size());
  uint32_t next = 0;
  for (size_t w = 0; w < workflows.size(); ++w) {
    const auto& snaps = workflows[w].snapshots;
    auto& lab = out.label[w];
    lab.resize(snaps.size());
    for (size_t s = 0; s < snaps.size(); ++s) {
      lab[s].resize(snaps[s]->face_count());
      for (size_t f = 0; f < lab[s].size(); ++f) {
        int32_t p = s ? steps[w][s][f] : kUnmatched;
        lab[s][f] = p == kUnmatched ? next++ : lab[s - 1][static_cast<size_t>(p)];
      }
    }
  }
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
      if (finals[w][f] != kUnmatched) sets.unite(ref_final[static_cast<size_t>(finals[w][f])], fin[f]);
  }
  // Exact identity across workflows: the first label each workflow has at a face position.
  std::unordered_map<uint64_t, std::vector<uint32_t>> at_position;  // hash -> first label per workflow (or UINT32_MAX)
  for (size_t w = 0; w < workflows.size(); ++w) {
    const auto& snaps = workflows[w].snapshots;
    for (size_t s = 0; s < snaps.size(); ++s) {
      if (s && snaps[s] == snaps[s - 1]) continue;
      MeshGraph g = distance::build_mesh_graph(*snaps[s]);
      auto hashes = matching::face_position_hashes(g);
      for (size_t f = 0; f < hashes.size(); ++f) {
        auto& firsts = at_position[hashes[f]];
        if (firsts.empty()) firsts.assign(workflows.size(), UINT32_MAX);
        if (firsts[w] == UINT32_MAX) firsts[w] = out.label[w][s][f];
      }
    }
  }
  for (const auto& [hash, firsts] : at_position) {
    uint32_t first = UINT32_MAX;
    for (uint32_t l : firsts)
      if (l != UINT32_MAX) {
        if (first == UINT32_MAX) first = l;
        else sets.unite(first, l);
      }
  }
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

size_t Comparison::closest(size_t i, size_t w) const {
  size_t best = first[w];
  for (size_t j = first[w] + 1; j < first[w + 1]; ++j)
    if (at(i, j) < at(i, best)) best = j;
  return best;
}

std::vector<double> Comparison::closest_distances(size_t w, size_t to) const {
  std::vector<double> out;
  for (size_t i = first[w]; i < first[w + 1]; ++i) out.push_back(at(i, closest(i, to)));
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
  std::vector<std::vector<std::vector<int32_t>>> steps(k);
  std::vector<std::vector<int32_t>> finals(k);
  // Jobs: each workflow's steps, and each final against the reference's.
  parallel_for(2 * k, o.threads, [&](size_t job) {
    if (job < k) steps[job] = intra_steps(workflows[job], o);
    else if (job > k) finals[job - k] = inter_final(workflows[0], workflows[job - k], o);
  });
  Comparison c;
  c.labels = label_faces(workflows, steps, finals);
  c.first.push_back(0);
  for (const auto& w : workflows) c.first.push_back(c.first.back() + w.snapshots.size());
  c.distance = distance_matrix(workflows, c.labels, o);
  return c;
}

}  // namespace mvcs::core::crosscomp
