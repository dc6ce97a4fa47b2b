// What rebuilding a version from a chain of deltas costs, in process: the figures behind
// vcs::chain_step_work() and the keyframe budget (vcs/store/MeshChain.h).
//
// Usage (from the build directory):
//   ./bench_chain [MESH] [VERSIONS] [RUNS]
//     MESH      default DATA/meshes/derived_ogre_subdiv1.obj (496,032 faces)
//     VERSIONS  strokes after the first version, default 100
//     RUNS      default 5 (medians are printed)
//
// Each stroke moves the 200 vertices nearest a random vertex by up to 0.002, as
// bench/stroke_session.py does. Printed: the first version's stored size (zstd -19) as
// the file, as a snapshot and as its delta; decoding the mesh as a snapshot (a keyframe
// load), rebuilding the first version from its delta, and rebuilding version k from the
// first in one pass (apply_chain) and one delta at a time (apply_delta), for several k;
// then the measured cost of one chain step in materialized elements, next to what
// vcs::chain_step_work() counts for it.
#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

#include <zstd.h>

#include "bench/bench_util.h"
#include "core/MeshFile.h"
#include "objects/DeltaChain.h"
#include "objects/MeshDelta.h"
#include "objects/MeshSnapshot.h"
#include "vcs/store/MeshChain.h"

namespace {
using namespace mvcs;
namespace fs = std::filesystem;

core::Mesh stroke(core::Mesh m, std::mt19937& rng) {
  const size_t n = m.vertex_count();
  size_t centre = std::uniform_int_distribution<size_t>(0, n - 1)(rng);
  std::vector<std::pair<double, uint32_t>> d(n);
  for (uint32_t v = 0; v < n; ++v) {
    double s = 0;
    for (int k = 0; k < 3; ++k) s += (m.positions[3 * v + k] - m.positions[3 * centre + k]) * (m.positions[3 * v + k] - m.positions[3 * centre + k]);
    d[v] = {s, v};
  }
  std::partial_sort(d.begin(), d.begin() + 200, d.end());
  std::normal_distribution<double> g(0, 1);
  double dir[3] = {g(rng), g(rng), g(rng)};
  std::uniform_real_distribution<double> size(0, 0.002);
  for (int i = 0; i < 200; ++i)
    for (int k = 0; k < 3; ++k) m.positions[3 * d[i].second + k] += dir[k] * size(rng);
  return m;
}

template <class F>
double time_ms(int runs, F&& f) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(1000 * bench::seconds_since(t0));
  }
  return bench::median(t);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path mesh_path = argc > 1 ? fs::path(argv[1]) : bench::shared_data() / "meshes/derived_ogre_subdiv1.obj";
  int versions = argc > 2 ? std::atoi(argv[2]) : 100;
  int runs = argc > 3 ? std::atoi(argv[3]) : 5;
  core::Mesh first =
      core::read_mesh(bench::read_all(mesh_path), *core::format_from_path(mesh_path.string()), mesh_path.string());
  const double elements = double(first.face_count() + first.vertex_count());
  std::mt19937 rng(1);
  std::vector<objects::MeshDelta> deltas;
  deltas.push_back(objects::decode_delta(objects::encode_delta(objects::compute_delta(nullptr, first, std::nullopt, 0))));
  core::Mesh cur = first, last;
  for (int i = 0; i < versions; ++i) {
    core::Mesh next = stroke(cur, rng);
    deltas.push_back(objects::decode_delta(objects::encode_delta(objects::compute_delta(&cur, next, objects::ObjectId{}, i + 1))));
    cur = std::move(next);
  }
  std::printf("%s: %zu faces, %zu vertices; %d strokes; load %s\n", mesh_path.filename().c_str(), first.face_count(),
              first.vertex_count(), versions, bench::load_average().c_str());
  std::string snap = objects::encode_snapshot(first);
  {
    // What the first version costs to keep, at gc's zstd level: the file itself, the
    // snapshot encoding (corner deltas: what a first version cost before the window
    // coding), and the first version's delta (corner windows).
    auto z19 = [](const std::string& b) {
      std::string z(ZSTD_compressBound(b.size()), '\0');
      return ZSTD_compress(z.data(), z.size(), b.data(), b.size(), 19);
    };
    const std::string file = bench::read_all(mesh_path), first_delta = objects::encode_delta(deltas[0]);
    std::printf("  stored at zstd -19: the file %zu bytes -> %zu; snapshot encoding %zu; first version's delta %zu\n",
                file.size(), z19(file), z19(snap), z19(first_delta));
  }
  double t_snap = time_ms(runs, [&] { (void)objects::decode_snapshot(snap); });
  double t_first = time_ms(runs, [&] { (void)objects::apply_delta(nullptr, deltas[0]); });
  std::printf("  decode snapshot              %8.1f ms\n  rebuild first version        %8.1f ms  (%.1f ns per element)\n",
              t_snap, t_first, 1e6 * t_first / elements);
  std::string stroke_bytes = objects::encode_delta(deltas[versions / 2]);
  double t_stroke = time_ms(runs, [&] { (void)objects::decode_delta(stroke_bytes); });
  std::printf("  decode a stroke's delta      %8.3f ms  (%zu bytes; the snapshot: %zu bytes, %.1f ns per byte)\n", t_stroke,
              stroke_bytes.size(), snap.size(), 1e6 * t_snap / double(snap.size()));
  double t1 = 0, tk = 0;
  int k_last = 0;
  for (int k : {1, 10, 25, 50, 100, 200, 400}) {
    if (k > versions) break;
    std::vector<const objects::MeshDelta*> chain;
    for (int i = 1; i <= k; ++i) chain.push_back(&deltas[i]);
    double one_pass = time_ms(runs, [&] { last = objects::apply_chain(&first, chain); });
    double stepwise = k <= 25 ? time_ms(runs, [&] {
      core::Mesh m = first;
      for (const auto* d : chain) m = objects::apply_delta(&m, *d);
    }) : 0;
    std::printf("  version %3d from the first: one pass %8.1f ms", k, one_pass);
    if (stepwise) std::printf(", one delta at a time %8.1f ms", stepwise);
    std::printf("\n");
    if (k == 1) t1 = one_pass;
    tk = one_pass, k_last = k;
  }
  if (last != cur && k_last == versions) std::printf("  MISMATCH: the rebuilt last version differs\n");
  if (k_last > 1) {
    double per_step = (tk - t1) / (k_last - 1);
    uint64_t counted = 0;
    for (int i = 2; i <= k_last; ++i)
      counted += vcs::chain_step_work(deltas[i].base, objects::encode_delta(deltas[i]).size());
    std::printf("  one chain step: %.3f ms = %.0f elements of materializing; chain_step_work counts %.0f\n", per_step,
                per_step / (t_first / elements), double(counted) / (k_last - 1));
  }
  return 0;
}
