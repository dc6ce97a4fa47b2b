// Issue 6 figures: 3DFlow summaries and MeshFlow clusters.
//
//   bench_summarize [RUNS [COMMITS [synthetic]]]   (default 3 runs, 2,000 commits; medians)
//
// 1. boxship (1,500 operations, 307 snapshots): `import-sequence` into a fresh LMDB
//    repository, then the 3DFlow summary of the path from the repository, then MeshFlow.
// 2. The mean spatial extent of 3DFlow's steps against uniform intervals at equal step
//    counts (thesis Fig. 3.9), on boxship and each scout-task artist, from the same
//    repositories. A step's extent is the diagonal of the bounding box of the faces its
//    commits add or delete (commit 0, the initial mesh, left out as check_summary.py does);
//    uniform intervals split the commits as numpy.array_split does.
// 3. A synthetic long history: 2,000 successive sculpt, delete and poke edits of
//    c3d_nefertiti.obj in the manner of shared/tools/edit_pair.py (made here in C++), at
//    least 1M added faces, summarized by core/depgraph (target: at most 20 s).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>

#include "bench/bench_util.h"
#include "core/MeshFile.h"
#include "core/depgraph/FaceInstances.h"
#include "core/depgraph/Levels.h"
#include "core/depgraph/Summarize.h"
#include "core/meshflow/Clusters.h"
#include "vcs/ops/ImportSequence.h"
#include "vcs/history/OperationHistory.h"
#include "vcs/history/PathSummary.h"

namespace dg = mvcs::core::depgraph;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

fs::path shared() { return fs::path(MVCS_SHARED_DIR) / "data"; }

std::string bench_read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

mvcs::objects::Signature who() { return {"Bench", "bench@example.com", 1700000000, 0}; }

fs::path fresh_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("mvcs-bench-summary-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// --- extents -----------------------------------------------------------------------

double extent(const std::vector<dg::Delta>& deltas, const std::vector<uint32_t>& commits) {
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  bool any = false;
  for (uint32_t j : commits) {
    if (j == 0) continue;
    for (const auto* fs : {&deltas[j].added, &deltas[j].deleted})
      for (const auto& c : fs->corners) {
        any = true;
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], c[k]), hi[k] = std::max(hi[k], c[k]);
      }
  }
  if (!any) return 0;
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                   (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

double mean_extent(const std::vector<dg::Delta>& deltas, const std::vector<std::vector<uint32_t>>& steps) {
  double s = 0;
  for (const auto& st : steps) s += extent(deltas, st);
  return s / double(steps.size());
}

std::vector<std::vector<uint32_t>> uniform(size_t n, size_t k) {
  std::vector<std::vector<uint32_t>> out;
  size_t base = n / k, extra = n % k, at = 0;
  for (size_t i = 0; i < k; ++i) {
    size_t len = base + (i < extra ? 1 : 0);
    std::vector<uint32_t> st;
    for (size_t j = 0; j < len; ++j) st.push_back(uint32_t(at++));
    out.push_back(std::move(st));
  }
  return out;
}

// Ratios at 5, 10 and 20 steps, and their mean.
void report_extents(const std::string& name, const mvcs::vcs::PathSummary& s, std::vector<double>& all) {
  std::printf("  %-22s commits %4zu:", name.c_str(), s.commits.size());
  double sum = 0;
  int count = 0;
  for (size_t k : {5, 10, 20}) {
    if (k > s.commits.size()) continue;
    double r = mean_extent(s.deltas, s.level(k)) / mean_extent(s.deltas, uniform(s.commits.size(), k));
    std::printf("  %2zu steps %.3f", k, r);
    sum += r;
    ++count;
    all.push_back(r);
  }
  std::printf("  mean %.3f\n", count ? sum / count : 0.0);
}

// --- the synthetic history ----------------------------------------------------------

struct Editor {
  std::vector<std::array<double, 3>> V;
  std::vector<std::array<uint32_t, 3>> F;
  std::vector<dg::FaceKey> key;  // per face, from its corners' positions
  std::mt19937_64 rng{20261212};
  double diag = 1;

  static dg::FaceKey key_of(const std::array<std::array<double, 3>, 3>& c) {
    int first = 0;
    for (int i = 1; i < 3; ++i)
      if (c[i] < c[first]) first = i;
    uint64_t a = 1469598103934665603ull, b = 0x9E3779B97F4A7C15ull;
    for (int i = 0; i < 3; ++i)
      for (double v : c[(first + i) % 3]) {
        uint64_t bits;
        std::memcpy(&bits, &v, 8);
        a = (a ^ bits) * 1099511628211ull;
        a ^= a >> 29;
        b = (b + bits) * 0xBF58476D1CE4E5B9ull;
        b ^= b >> 31;
      }
    return {a, b};
  }
  std::array<std::array<double, 3>, 3> corners(size_t f) const { return {V[F[f][0]], V[F[f][1]], V[F[f][2]]}; }
  void rekey(size_t f) { key[f] = key_of(corners(f)); }
  void emit(dg::DeltaFaces& d, size_t f) const {
    d.keys.push_back(key[f]);
    for (uint32_t v : F[f]) d.corners.push_back(V[v]);
    d.offsets.push_back(uint32_t(d.corners.size()));
  }
  double uniform01() { return std::uniform_real_distribution<double>(0, 1)(rng); }
  size_t random_vertex_in_use() { return F[std::uniform_int_distribution<size_t>(0, F.size() - 1)(rng)][0]; }

  std::vector<uint8_t> region(double frac) {
    const auto& c = V[random_vertex_in_use()];
    double r2 = (frac * diag) * (frac * diag);
    std::vector<uint8_t> in(F.size(), 0);
    for (size_t f = 0; f < F.size(); ++f) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        double m = (V[F[f][0]][k] + V[F[f][1]][k] + V[F[f][2]][k]) / 3 - c[k];
        d2 += m * m;
      }
      in[f] = d2 < r2;
    }
    return in;
  }

  dg::Delta sculpt(double frac) {
    const auto c = V[random_vertex_in_use()];
    double R = frac * diag, h = 0.25 * R * (uniform01() < 0.5 ? 1 : -1);
    std::vector<double> w(V.size(), 0);
    std::vector<uint8_t> moved(V.size(), 0);
    for (size_t v = 0; v < V.size(); ++v) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += (V[v][k] - c[k]) * (V[v][k] - c[k]);
      double t = 1 - d2 / (R * R);
      if (t > 0) w[v] = t * t, moved[v] = 1;
    }
    std::vector<std::array<double, 3>> N(V.size(), {0, 0, 0});
    std::vector<size_t> touched;
    for (size_t f = 0; f < F.size(); ++f) {
      const auto& t = F[f];
      if (!(moved[t[0]] || moved[t[1]] || moved[t[2]])) continue;
      touched.push_back(f);
      auto a = V[t[0]], b = V[t[1]], e = V[t[2]];
      std::array<double, 3> u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, q{e[0] - a[0], e[1] - a[1], e[2] - a[2]};
      std::array<double, 3> n{u[1] * q[2] - u[2] * q[1], u[2] * q[0] - u[0] * q[2], u[0] * q[1] - u[1] * q[0]};
      for (uint32_t v : t)
        for (int k = 0; k < 3; ++k) N[v][k] += n[k];
    }
    dg::Delta d;
    for (size_t f : touched) emit(d.deleted, f);
    for (size_t v = 0; v < V.size(); ++v) {
      if (!moved[v]) continue;
      double len = std::sqrt(N[v][0] * N[v][0] + N[v][1] * N[v][1] + N[v][2] * N[v][2]);
      if (len < 1e-12) continue;
      for (int k = 0; k < 3; ++k) V[v][k] += h * w[v] * N[v][k] / len;
    }
    for (size_t f : touched) {
      rekey(f);
      emit(d.added, f);
    }
    return d;
  }

  dg::Delta remove(double frac) {
    auto in = region(frac);
    dg::Delta d;
    std::vector<std::array<uint32_t, 3>> keepF;
    std::vector<dg::FaceKey> keepK;
    for (size_t f = 0; f < F.size(); ++f) {
      if (in[f]) emit(d.deleted, f);
      else keepF.push_back(F[f]), keepK.push_back(key[f]);
    }
    if (keepF.size() < 1000) return dg::Delta{};  // never empty the mesh
    F = std::move(keepF);
    key = std::move(keepK);
    return d;
  }

  dg::Delta poke(double frac) {
    auto in = region(frac);
    dg::Delta d;
    size_t n = F.size();
    for (size_t f = 0; f < n; ++f) {
      if (!in[f]) continue;
      emit(d.deleted, f);
      auto t = F[f];
      std::array<double, 3> c{};
      for (int k = 0; k < 3; ++k) c[k] = (V[t[0]][k] + V[t[1]][k] + V[t[2]][k]) / 3;
      uint32_t cv = uint32_t(V.size());
      V.push_back(c);
      F[f] = {t[0], t[1], cv};
      rekey(f);
      emit(d.added, f);
      for (int k = 1; k < 3; ++k) {
        F.push_back({t[k], t[(k + 1) % 3], cv});
        key.push_back({});
        rekey(F.size() - 1);
        emit(d.added, F.size() - 1);
      }
    }
    return d;
  }
};

std::vector<dg::Delta> synthetic_history(size_t commits, size_t* added_total) {
  auto m = mvcs::core::read_mesh(bench_read(shared() / "meshes/c3d_nefertiti.obj"), mvcs::core::MeshFormat::Obj,
                                 "c3d_nefertiti.obj");
  Editor e;
  for (size_t v = 0; v < m.vertex_count(); ++v) e.V.push_back({m.positions[3 * v], m.positions[3 * v + 1], m.positions[3 * v + 2]});
  for (size_t f = 0; f < m.face_count(); ++f) {
    uint32_t b = m.face_offsets[f];
    for (uint32_t c = b + 1; c + 1 < m.face_offsets[f + 1]; ++c)
      e.F.push_back({m.corner_vertices[b], m.corner_vertices[c], m.corner_vertices[c + 1]});
  }
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (const auto& p : e.V)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  e.diag = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  e.key.resize(e.F.size());
  std::vector<dg::Delta> deltas(1);
  for (size_t f = 0; f < e.F.size(); ++f) {
    e.rekey(f);
    e.emit(deltas[0].added, f);
  }
  *added_total = deltas[0].added.size();
  while (deltas.size() < commits) {
    double r = e.uniform01();
    dg::Delta d = r < 0.6 ? e.sculpt(0.04) : r < 0.8 ? e.remove(0.01) : e.poke(0.006);
    if (d.added.size() + d.deleted.size() == 0) continue;
    *added_total += d.added.size();
    deltas.push_back(std::move(d));
  }
  return deltas;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  size_t commits = argc > 2 ? size_t(std::max(2, std::atoi(argv[2]))) : 2000;
  bool only_synthetic = argc > 3 && std::string(argv[3]) == "synthetic";
  std::printf("bench_summarize: %d runs, medians\n\n", runs);
  if (!only_synthetic) {

  // 1. boxship through the repository.
  std::vector<double> t_import, t_summary, t_meshflow;
  mvcs::vcs::PathSummary box;
  size_t ops = 0, clusters10 = 0;
  for (int r = 0; r < runs; ++r) {
    fs::path dir = fresh_dir("boxship");
    auto repo = mvcs::vcs::Repository::init(dir);
    mvcs::vcs::ImportOptions o;
    o.dir = shared() / "workflows/boxship";
    o.author = o.committer = who();
    auto t0 = Clock::now();
    auto imp = mvcs::vcs::import_sequence(repo, o);
    t_import.push_back(bench::seconds_since(t0));
    ops = imp.operations;
    t0 = Clock::now();
    box = mvcs::vcs::summarize_path(repo, imp.path);
    t_summary.push_back(bench::seconds_since(t0));
    t0 = Clock::now();
    auto h = mvcs::vcs::operation_history(repo, imp.path);
    auto levels = mvcs::core::meshflow::cluster_levels(h.ops);
    t_meshflow.push_back(bench::seconds_since(t0));
    clusters10 = levels[10].size();
    fs::remove_all(dir);
  }
  std::printf("boxship: %zu operations, %zu commits of the mesh\n", ops, box.commits.size());
  std::printf("  import-sequence        %8.3f s\n", bench::median(t_import));
  std::printf("  3DFlow summary (repo)  %8.3f s   (all %zu levels available)\n", bench::median(t_summary),
              box.commits.size());
  std::printf("  MeshFlow 11 levels     %8.3f s   (level 10: %zu clusters)\n\n", bench::median(t_meshflow), clusters10);

  // 2. Extents against uniform intervals.
  std::printf("mean step extent, 3DFlow / uniform intervals (< 1 is tighter):\n");
  std::vector<double> ratios;
  report_extents("boxship", box, ratios);
  std::vector<double> scout;
  for (int a = 0; a < 5; ++a) {
    fs::path dir = fresh_dir("scout" + std::to_string(a));
    auto repo = mvcs::vcs::Repository::init(dir);
    mvcs::vcs::ImportOptions o;
    o.dir = shared() / ("workflows/scout-task/artist" + std::to_string(a));
    o.author = o.committer = who();
    auto imp = mvcs::vcs::import_sequence(repo, o);
    auto s = mvcs::vcs::summarize_path(repo, imp.path);
    report_extents("scout-task/artist" + std::to_string(a), s, scout);
    fs::remove_all(dir);
  }
  double box_mean = 0, scout_mean = 0;
  for (double r : ratios) box_mean += r / double(ratios.size());
  for (double r : scout) scout_mean += r / double(scout.size());
  std::printf("  boxship mean ratio %.3f; scout-task mean ratio %.3f (median %.3f)\n\n", box_mean, scout_mean,
              bench::median(scout));

  }

  // 3. The synthetic long history.
  size_t added = 0;
  auto t0 = Clock::now();
  auto deltas = synthetic_history(commits, &added);
  double t_gen = bench::seconds_since(t0);
  size_t deleted = 0;
  for (const auto& d : deltas) deleted += d.deleted.size();
  std::printf("synthetic nefertiti history: %zu commits, %zu added faces, %zu deleted (made in %.1f s)\n",
              deltas.size(), added, deleted, t_gen);
  std::vector<double> t_sum;
  dg::Summary s;
  for (int r = 0; r < runs; ++r) {
    t0 = Clock::now();
    auto fi = dg::resolve_faces(deltas);
    s = dg::summarize(deltas, fi);
    t_sum.push_back(bench::seconds_since(t0));
  }
  std::printf("  summarize (resolve faces + depgraph + contraction)  %8.3f s  (target <= 20 s)\n",
              bench::median(t_sum));
  t0 = Clock::now();
  size_t total_steps = 0;
  for (size_t k : dg::displayed_levels(deltas.size())) total_steps += dg::level(s, k).size();
  std::printf("  displayed levels (%zu of them, %zu steps)  %8.3f s\n", dg::displayed_levels(deltas.size()).size(),
              total_steps, bench::seconds_since(t0));
  return 0;
}
