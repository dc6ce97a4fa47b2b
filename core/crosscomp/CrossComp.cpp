#include "core/crosscomp/CrossComp.h"

#include <algorithm>
#include <atomic>
#include <functional>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <thread>
#include <unordered_map>

#include "core/UnionFind.h"
#include "core/distance/SnapshotDistance.h"
#include "core/crosscomp/TimelineAlignment.h"

namespace mvcs::core::crosscomp {
namespace {

using distance::kUnmatched;
using distance::MeshGraph;

// Runs job(i) for i in [0, n) on `threads` threads, each taking the next i; `report`
// (optional) hears how many are done, from the calling thread only.
template <class Job>
void parallel_for(size_t n, unsigned threads, const Job& job, const std::function<void(size_t)>& report = {}) {
  std::atomic<size_t> next{0}, done{0};
  auto work = [&](bool caller) {
    for (size_t i; (i = next.fetch_add(1)) < n;) {
      job(i);
      const size_t d = done.fetch_add(1) + 1;
      if (caller && report) report(d);
    }
  };
  std::vector<std::jthread> pool;
  for (unsigned t = 1; t < std::max(1u, threads); ++t) pool.emplace_back(work, false);
  work(true);
  pool.clear();
  if (report) report(n);
}

}  // namespace

WorkflowGraphs::WorkflowGraphs(const std::vector<Workflow>& workflows, unsigned threads) {
  std::vector<const Mesh*> meshes;
  std::vector<std::vector<size_t>> index(workflows.size());
  for (size_t w = 0; w < workflows.size(); ++w) {
    const auto& snaps = workflows[w].snapshots;
    for (size_t s = 0; s < snaps.size(); ++s) {
      if (s == 0 || snaps[s] != snaps[s - 1]) meshes.push_back(snaps[s]);
      index[w].push_back(meshes.size() - 1);
    }
  }
  graphs_.resize(meshes.size());
  parallel_for(meshes.size(), threads, [&](size_t i) { graphs_[i] = distance::build_mesh_graph(*meshes[i]); });
  at_.resize(workflows.size());
  for (size_t w = 0; w < workflows.size(); ++w)
    for (size_t i : index[w]) at_[w].push_back(&graphs_[i]);
}

std::vector<int32_t> intra_step(const WorkflowGraphs& g, size_t w, size_t s, const CrossCompOptions& o) {
  if (!g.unchanged(w, s)) return matching::match_graphs(g.at(w, s - 1), g.at(w, s), o.intra).face_b_to_a;
  std::vector<int32_t> same(g.at(w, s).face_count());
  for (size_t f = 0; f < same.size(); ++f) same[f] = static_cast<int32_t>(f);
  return same;
}

std::vector<std::vector<int32_t>> intra_steps(const WorkflowGraphs& g, size_t w, const CrossCompOptions& o) {
  std::vector<std::vector<int32_t>> steps(g.snapshots(w));
  for (size_t s = 1; s < steps.size(); ++s) steps[s] = intra_step(g, w, s, o);
  return steps;
}

std::vector<int32_t> inter_final(const WorkflowGraphs& g, size_t w, const CrossCompOptions& o) {
  return matching::match_graphs(g.at(0, g.snapshots(0) - 1), g.at(w, g.snapshots(w) - 1), o.inter).face_b_to_a;
}

std::vector<std::pair<size_t, size_t>> aligned_places(const WorkflowGraphs& g, size_t w,
                                                      const std::vector<std::vector<int32_t>>& reference_steps,
                                                      const std::vector<std::vector<int32_t>>& steps,
                                                      const CrossCompOptions& o) {
  auto shapes = [&](size_t wf) {
    std::vector<ShapeSignature> out;
    for (size_t s = 0; s < g.snapshots(wf); ++s)
      out.push_back(s && g.unchanged(wf, s) ? out.back() : shape_signature(*g.at(wf, s).mesh));
    return out;
  };
  auto creates = [](const std::vector<std::vector<int32_t>>& st, size_t s) {
    return s == 0 || std::find(st[s].begin(), st[s].end(), kUnmatched) != st[s].end();
  };
  const std::vector<size_t> partner = align_shapes(shapes(0), shapes(w));
  // Where to match: wherever either side created faces since the last such place.
  std::vector<std::pair<size_t, size_t>> places;
  bool pending = false;
  for (size_t i = 0, seen = 0; i < partner.size(); ++i) {
    pending = pending || creates(reference_steps, i);
    for (; seen <= partner[i]; ++seen) pending = pending || creates(steps, seen);
    // The finals are matched by inter_final.
    if (!pending || (i + 1 == partner.size() && partner[i] + 1 == g.snapshots(w))) continue;
    places.emplace_back(i, partner[i]);
    pending = false;
  }
  // Past the budget, evenly spaced places: faces created in between are matched at the
  // next one if they live that long.
  const size_t budget = std::max<size_t>(1, o.max_aligned_matches), count = std::min(places.size(), budget);
  std::vector<std::pair<size_t, size_t>> out;
  for (size_t k = 0; k < count; ++k) out.push_back(places[count == places.size() ? k : (k + 1) * places.size() / count - 1]);
  return out;
}

namespace {

// hashes[w][s]: face_position_hashes of snapshot s of workflow w (an unchanged snapshot
// shares its predecessor's, left empty).
using PositionHashes = std::vector<std::vector<std::vector<uint64_t>>>;

PositionHashes position_hashes(const WorkflowGraphs& g, unsigned threads) {
  PositionHashes out(g.workflows());
  std::vector<std::pair<size_t, size_t>> jobs;
  for (size_t w = 0; w < g.workflows(); ++w) {
    out[w].resize(g.snapshots(w));
    for (size_t s = 0; s < g.snapshots(w); ++s)
      if (s == 0 || !g.unchanged(w, s)) jobs.emplace_back(w, s);
  }
  parallel_for(jobs.size(), threads, [&](size_t j) {
    auto [w, s] = jobs[j];
    out[w][s] = matching::face_position_hashes(g.at(w, s));
  });
  return out;
}

// Local labels, numbered across all workflows: a face's label is its predecessor's, or
// where the intra-correspondence has none, the label of the latest face of the workflow
// at exactly its position that no face of this snapshot carries (an undo brings back the
// faces it restores, not new ones), or else a new one.
uint32_t local_labels(const WorkflowGraphs& g, const Correspondences& c, const PositionHashes& hashes, Labels& out) {
  out.label.resize(g.workflows());
  uint32_t next = 0;
  std::vector<uint32_t> in_snapshot;  // label -> the last snapshot (+1) that carries it
  for (size_t w = 0; w < g.workflows(); ++w) {
    auto& lab = out.label[w];
    lab.resize(g.snapshots(w));
    std::unordered_map<uint64_t, uint32_t> latest;  // position hash -> label
    for (size_t s = 0; s < lab.size(); ++s) {
      lab[s].assign(g.at(w, s).face_count(), UINT32_MAX);
      const bool same = s && g.unchanged(w, s);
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

// Sets of labels that are one face of the task: never two labels of one workflow in a
// set, so that a snapshot carries each label at most once.
class TaskFaces {
 public:
  explicit TaskFaces(const std::vector<uint32_t>& owner) : sets_(owner.size()), members_(owner.size()) {
    for (uint32_t l = 0; l < owner.size(); ++l) members_[l] = {owner[l]};
  }
  // Joins the sets of x and y unless they share a workflow.
  void unite(uint32_t x, uint32_t y) {
    x = sets_.find(x);
    y = sets_.find(y);
    if (x == y) return;
    const auto &mx = members_[x], &my = members_[y];
    for (size_t i = 0, j = 0; i < mx.size() && j < my.size();) {
      if (mx[i] == my[j]) return;
      mx[i] < my[j] ? ++i : ++j;
    }
    std::vector<uint32_t> joined;
    std::merge(mx.begin(), mx.end(), my.begin(), my.end(), std::back_inserter(joined));
    sets_.unite(x, y);
    const uint32_t root = sets_.find(x);
    members_[root] = std::move(joined);
    members_[root == x ? y : x].clear();
  }
  uint32_t find(uint32_t l) { return sets_.find(l); }

 private:
  UnionFind sets_;
  std::vector<std::vector<uint32_t>> members_;  // root -> its workflows, sorted
};

// Joins the labels of faces at bit-identical positions in two workflows (the first
// label each workflow has at a position).
void unite_identical(const Labels& labels, const PositionHashes& hashes, TaskFaces& sets) {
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

// Joins a match's faces' labels: face f of workflow w's snapshot to face map[f] of the
// reference's.
void unite_matched(const std::vector<uint32_t>& reference, const std::vector<uint32_t>& own,
                   const std::vector<int32_t>& map, TaskFaces& sets) {
  for (size_t f = 0; f < map.size(); ++f)
    if (map[f] != kUnmatched) sets.unite(reference[static_cast<size_t>(map[f])], own[f]);
}

}  // namespace

Labels label_faces(const WorkflowGraphs& g, const Correspondences& c, unsigned threads) {
  Labels out;
  const PositionHashes hashes = position_hashes(g, threads);
  const uint32_t next = local_labels(g, c, hashes, out);
  std::vector<uint32_t> owner(next);  // the workflow a local label belongs to
  for (size_t w = 0; w < g.workflows(); ++w)
    for (const auto& snap : out.label[w])
      for (uint32_t l : snap) owner[l] = static_cast<uint32_t>(w);
  // The finals first (the thesis's inter-correspondence), then exact identity, then the
  // matches along the way in time order: where they disagree, the earlier one holds.
  TaskFaces sets(owner);
  for (size_t w = 1; w < g.workflows(); ++w) unite_matched(out.label[0].back(), out.label[w].back(), c.finals[w], sets);
  unite_identical(out, hashes, sets);
  for (size_t w = 1; w < c.aligned.size(); ++w)
    for (const AlignedMatch& m : c.aligned[w])
      unite_matched(out.label[0][m.reference_snapshot], out.label[w][m.snapshot], m.face_to_reference, sets);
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

std::vector<double> distance_matrix(const WorkflowGraphs& g, const Labels& labels, const CrossCompOptions& o,
                                    CompareProgress* progress) {
  // One unit for the whole matrix: the average edge over all the snapshots.
  double length = 0;
  uint64_t edges = 0;
  for (const auto& graph : g.distinct()) length += graph.edge_length_sum, edges += graph.edge_count;
  distance::SnapshotDistanceOptions so;
  so.terms = o.distance;
  so.scale = edges && length > 0 && std::isfinite(length) ? double(edges) / length : 1;
  so.threads = o.threads;
  std::vector<std::vector<distance::LabelledGraph>> sequences(g.workflows());
  for (size_t w = 0; w < g.workflows(); ++w)
    for (size_t s = 0; s < g.snapshots(w); ++s) sequences[w].push_back({&g.at(w, s), &labels.label[w][s]});
  size_t rows = 0;
  for (const auto& seq : sequences) rows += seq.size();
  if (progress) progress->stage("Comparing snapshots", rows);
  return distance::snapshot_distances(sequences, static_cast<uint32_t>(labels.global + labels.local), so,
                                      [&](size_t done) {
                                        if (progress) progress->advance(done);
                                      });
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

namespace {

// Whether a kept map fits: one entry per face of b, each kUnmatched or a face of a, no
// face of a twice.
bool fits(const std::vector<int32_t>& map, const MeshGraph& a, const MeshGraph& b) {
  if (map.size() != b.face_count()) return false;
  std::vector<bool> used(a.face_count());
  for (int32_t f : map) {
    if (f == kUnmatched) continue;
    if (f < 0 || uint32_t(f) >= a.face_count() || used[size_t(f)]) return false;
    used[size_t(f)] = true;
  }
  return true;
}

// The matchings compare_workflows needs: each one's two snapshots and where it goes.
struct Job {
  SnapshotRef a, b;
  bool inter;
  std::vector<int32_t>* out;
};

// Fills each job's map from the cache where it fits, computes the rest on the threads,
// and hands those to the cache.
void run_matchings(const WorkflowGraphs& g, std::vector<Job> jobs, const CrossCompOptions& o, MatchCache* cache,
                   CompareProgress* progress, std::string_view stage) {
  auto graph = [&](SnapshotRef r) -> const MeshGraph& { return g.at(r.workflow, r.snapshot); };
  std::vector<Job> todo;
  for (Job& j : jobs) {
    auto kept = cache ? cache->find(j.a, j.b, j.inter) : std::nullopt;
    if (kept && fits(*kept, graph(j.a), graph(j.b))) *j.out = std::move(*kept);
    else todo.push_back(j);
  }
  if (progress) progress->stage(stage, todo.size());
  parallel_for(
      todo.size(), o.threads,
      [&](size_t k) {
        const Job& j = todo[k];
        *j.out = matching::match_graphs(graph(j.a), graph(j.b), j.inter ? o.inter : o.intra).face_b_to_a;
      },
      [&](size_t done) {
        if (progress) progress->advance(done);
      });
  if (cache)
    for (const Job& j : todo) cache->keep(j.a, j.b, j.inter, *j.out);
}

}  // namespace

Comparison compare_workflows(const std::vector<Workflow>& workflows, const CrossCompOptions& o, MatchCache* cache,
                             CompareProgress* progress) {
  if (workflows.empty()) throw std::invalid_argument("compare_workflows: no workflows");
  for (const auto& w : workflows)
    if (w.snapshots.empty()) throw std::invalid_argument("compare_workflows: a workflow without snapshots");
  const size_t k = workflows.size();
  const WorkflowGraphs g(workflows, o.threads);
  Correspondences cor;
  cor.steps.resize(k);
  cor.finals.resize(k);
  cor.aligned.resize(k);
  // Every step of every workflow (an unchanged snapshot needs no matching), and each
  // final against the reference's.
  std::vector<Job> jobs;
  for (size_t w = 0; w < k; ++w) {
    cor.steps[w].resize(g.snapshots(w));
    for (size_t s = 1; s < g.snapshots(w); ++s)
      if (g.unchanged(w, s)) cor.steps[w][s] = intra_step(g, w, s, o);
      else jobs.push_back({{w, s - 1}, {w, s}, false, &cor.steps[w][s]});
  }
  for (size_t w = 1; w < k; ++w) jobs.push_back({{0, g.snapshots(0) - 1}, {w, g.snapshots(w) - 1}, true, &cor.finals[w]});
  run_matchings(g, std::move(jobs), o, cache, progress, "Matching snapshots");
  if (o.align_timelines) {
    for (size_t w = 1; w < k; ++w)
      for (auto [i, j] : aligned_places(g, w, cor.steps[0], cor.steps[w], o)) cor.aligned[w].push_back({i, j, {}});
    std::vector<Job> along;
    for (size_t w = 1; w < k; ++w)
      for (AlignedMatch& m : cor.aligned[w])
        along.push_back({{0, m.reference_snapshot}, {w, m.snapshot}, true, &m.face_to_reference});
    run_matchings(g, std::move(along), o, cache, progress, "Matching workflows");
  }
  Comparison c;
  c.labels = label_faces(g, cor, o.threads);
  c.first.push_back(0);
  for (size_t w = 0; w < k; ++w) c.first.push_back(c.first.back() + g.snapshots(w));
  c.distance = distance_matrix(g, c.labels, o, progress);
  return c;
}

}  // namespace mvcs::core::crosscomp
