// Blame on the boxship workflow: its 307 snapshots committed one by one to one path
// (snapshots that change nothing make no commit), then `mvcs blame` timed.
//
// Usage (from the build directory):
//   ./bench_blame [CLI] [RUNS]
//     CLI   the mvcs binary (default ./mvcs, else the mvcs next to this program)
//     RUNS  default 5
//
// The repository is built in process through the library (create_commit), on LMDB in a
// temporary directory. Then, each RUNS times: `mvcs blame ship.obj --json` and the table
// form through the CLI (wall and CPU time of the child), and vcs::blame() in process.
// Medians are printed. It also checks every face's commit against a brute-force scan of
// the snapshots (the face must be in that commit's snapshot and every later one, and
// absent from the one before) and prints the number of mismatches (must be 0).
#include <cstdio>
#include <set>

#include "bench/bench_util.h"
#include "core/MeshFile.h"
#include "objects/MeshRecords.h"
#include "vcs/ops/Add.h"
#include "vcs/history/Blame.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/repo/Repository.h"

namespace {

using namespace mvcs;

struct KeyLess {
  bool operator()(const objects::RecordKey& a, const objects::RecordKey& b) const {
    return a.high != b.high ? a.high < b.high : a.low < b.low;
  }
};

core::Mesh load(const bench::fs::path& p) {
  return core::read_mesh(bench::read_all(p), core::MeshFormat::Obj, p.string());
}

}  // namespace

int main(int argc, char** argv) {
  bench::fs::path cli = bench::default_cli(argc > 1 ? argv[1] : nullptr);
  int runs = argc > 2 ? std::atoi(argv[2]) : 5;
  bench::fs::path data = bench::shared_data() / "workflows/boxship";
  bench::fs::path dir = bench::make_temp_dir("blame");
  bench::set_identity();
  std::vector<std::pair<int, objects::ObjectId>> committed;
  auto t0 = std::chrono::steady_clock::now();
  {
    vcs::Repository repo = vcs::Repository::init(dir);
    for (int step = 0; step <= 306; ++step) {
      char name[16];
      std::snprintf(name, sizeof name, "%04d.obj", step);
      bench::fs::copy_file(data / name, dir / "ship.obj", bench::fs::copy_options::overwrite_existing);
      if (step == 0) vcs::add(repo, {"ship.obj"});
      vcs::CommitOptions o;
      o.message = "step " + std::to_string(step);
      o.author = o.committer = {"Bench", "bench@example.com", 1700000000 + step, 0};
      o.all = true;
      vcs::CommitResult r = vcs::create_commit(repo, o);
      if (!r.nothing_to_commit) committed.emplace_back(step, r.id);
    }
  }
  double build_s = bench::seconds_since(t0);
  std::printf("boxship: %zu of 307 snapshots changed the mesh and were committed (%.2f s)\n", committed.size(), build_s);

  std::vector<double> json_wall, json_cpu, table_wall, lib;
  for (int i = 0; i < runs; ++i) {
    auto r = bench::run_ok({cli.string(), "blame", "ship.obj", "--json"}, dir);
    json_wall.push_back(r.seconds);
    json_cpu.push_back(r.cpu_seconds);
    table_wall.push_back(bench::run_ok({cli.string(), "blame", "ship.obj"}, dir).seconds);
  }
  vcs::Repository repo = vcs::Repository::open(dir);
  vcs::Blame b;
  for (int i = 0; i < runs; ++i) {
    auto t = std::chrono::steady_clock::now();
    b = vcs::blame(repo, "ship.obj");
    lib.push_back(bench::seconds_since(t));
  }
  std::printf("blame of %zu faces over %zu commits: %zu commits own faces\n", b.face_commit.size(), b.history_steps,
              b.commits.size());
  std::printf("  mvcs blame --json   median %.3f s wall, %.3f s CPU (%d runs)\n", bench::median(json_wall),
              bench::median(json_cpu), runs);
  std::printf("  mvcs blame (table)  median %.3f s wall\n", bench::median(table_wall));
  std::printf("  vcs::blame()        median %.3f s in process\n", bench::median(lib));

  // Brute force over the snapshots.
  std::vector<std::set<objects::RecordKey, KeyLess>> present;
  char name[16];
  for (const auto& [step, id] : committed) {
    std::snprintf(name, sizeof name, "%04d.obj", step);
    auto keys = objects::face_keys(load(data / name));
    present.emplace_back(keys.begin(), keys.end());
  }
  std::snprintf(name, sizeof name, "%04d.obj", committed.back().first);
  auto keys = objects::face_keys(load(data / name));
  size_t mismatches = 0;
  for (size_t f = 0; f < keys.size(); ++f) {
    size_t j = present.size() - 1;
    while (j > 0 && present[j - 1].count(keys[f])) --j;
    if (b.commits[b.face_commit[f]].id != committed[j].second) ++mismatches;
  }
  std::printf("  brute-force check: %zu mismatches of %zu faces\n", mismatches, keys.size());
  bench::fs::remove_all(dir);
  return mismatches ? 1 : 0;
}
