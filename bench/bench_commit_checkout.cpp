// Commit and checkout latency of the mvcs CLI on one large mesh, as a user sees it.
//
// Usage (from the build directory):
//   ./bench_commit_checkout [CLI] [MESH] [RUNS]
//     CLI   the mvcs binary (default ./mvcs, else the mvcs next to this program)
//     MESH  default DATA/meshes/derived_ogre_subdiv1.obj (496,032 faces), DATA being
//           $MVCS_SHARED_DATA or the shared/data directory beside the source tree
//     RUNS  default 5
//
// Each run, in a fresh temporary repository, times these CLI commands (fork/exec/wait4,
// wall clock; the peak RSS is the child's ru_maxrss):
//   add     `mvcs add part.obj`          first version
//   commit  `mvcs commit -m v1`
//   restore `rm part.obj; mvcs restore part.obj`   writes the first version back
//   edit    `mvcs commit -a -m v2`       after moving one vertex (file rewritten)
//   switch  `mvcs switch base` (writes v1) and `mvcs switch main` (writes v2), right
//           after the commit, as a user would run them
//   switch (clean)  `mvcs switch base` again, after `sleep 2.1; mvcs add part.obj` has
//           refreshed the index entry: without that, mvcs treats the work file as
//           "racily clean" and re-reads and re-parses it to check for local changes
//           (docs/benchmarks.md explains; the difference is that cost)
// Restored files are checked against the expected mesh (outside the timings).
// Wall time and the child's CPU time (user+sys) are both printed: on a loaded machine
// the CPU time is the steadier figure.
//
// Then, in-process through the library API, it times the phases that make up `add`,
// `commit -a` after a one-vertex edit, and `restore`, to show where the time goes.
//
// Targets: add+commit of the first version <= 1.5 s; restore (checkout) <= 1 s.
#include <cinttypes>
#include <cstdio>
#include <functional>
#include <map>
#include <random>
#include <thread>

#include "bench/bench_util.h"
#include "core/MeshFile.h"
#include "objects/MeshDelta.h"
#include "objects/MeshSnapshot.h"
#include "vcs/ops/Add.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/store/MeshChain.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Repository.h"
#include "vcs/worktree/WorkFile.h"
#include "vcs/worktree/WorkTree.h"

namespace {

using namespace mvcs;
namespace fs = std::filesystem;
using bench::median;

constexpr double kTargetFirstCommit = 1.5;
constexpr double kTargetCheckout = 1.0;

core::Mesh edited(core::Mesh m, uint32_t seed) {
  std::mt19937 rng(seed);
  size_t v = std::uniform_int_distribution<size_t>(0, m.vertex_count() - 1)(rng);
  m.positions[3 * v + 0] += 1e-3;
  m.positions[3 * v + 1] -= 1e-3;
  return m;
}

struct Series {
  std::vector<double> s, cpu;
  std::vector<long> rss;
  void add(const bench::ProcResult& r) {
    s.push_back(r.seconds);
    cpu.push_back(r.cpu_seconds);
    rss.push_back(r.max_rss_kb);
  }
  long max_rss() const { return rss.empty() ? 0 : *std::max_element(rss.begin(), rss.end()); }
};

void print_row(const char* name, const char* cmd, const Series& x, double target) {
  double m = median(x.s);
  std::printf("  %-15s %7.3f s  (min %.3f, max %.3f)  cpu %.3f s  peak RSS %6.1f MB", name, m,
              *std::min_element(x.s.begin(), x.s.end()), *std::max_element(x.s.begin(), x.s.end()),
              median(x.cpu), x.max_rss() / 1024.0);
  if (target > 0) std::printf("  target <= %.1f s: ratio %.2f %s", target, m / target, m <= target ? "OK" : "MISSED");
  std::printf("\n      $ %s\n", cmd);
}

void check_mesh(const fs::path& file, const core::Mesh& expected, const char* what) {
  std::string bytes = bench::read_all(file);
  core::Mesh m = core::read_mesh(bytes, core::MeshFormat::Obj, file.string());
  if (!(m == expected)) {
    std::fprintf(stderr, "ERROR: %s wrote a different mesh to %s\n", what, file.c_str());
    std::exit(3);
  }
}

// MeshChain::load returns a mesh or a shared pointer to one, depending on the version.
[[maybe_unused]] const core::Mesh& deref(const core::Mesh& m) { return m; }
template <class P>
const core::Mesh& deref(const P& p) { return *p; }

// ---- in-process phases --------------------------------------------------------------

struct Phases {
  std::vector<std::string> order;
  std::map<std::string, std::vector<double>> t;
  template <class F>
  auto time(const std::string& name, F&& f) {
    if (!t.count(name)) order.push_back(name);
    auto t0 = std::chrono::steady_clock::now();
    if constexpr (std::is_void_v<decltype(f())>) {
      f();
      t[name].push_back(bench::seconds_since(t0));
    } else {
      auto r = f();
      t[name].push_back(bench::seconds_since(t0));
      return r;
    }
  }
  void print(const char* title) const {
    std::printf("\n  %s\n", title);
    for (const auto& n : order) std::printf("    %-52s %8.1f ms\n", n.c_str(), median(t.at(n)) * 1e3);
  }
};

void profile(const fs::path& mesh_path, const core::Mesh& original, const core::Mesh& v2, int runs) {
  Phases first, second, out, api;
  for (int run = 0; run < runs; ++run) {
    fs::path dir = bench::make_temp_dir("mvcs-bench-phases");
    fs::copy_file(mesh_path, dir / "part.obj");
    {
      auto repo = vcs::Repository::init(dir);
      // Whole API calls, for comparison with the CLI figures.
      api.time("vcs::add(part.obj)  [v1]", [&] { vcs::add(repo, {"part.obj"}); });
      vcs::CommitOptions o;
      o.message = "v1";
      o.author = o.committer = objects::Signature{"Bench", "bench@example.com", 1700000000, 0};
      api.time("vcs::create_commit  [v1]", [&] { vcs::create_commit(repo, o); });
      bench::write_all(dir / "part.obj", core::write_mesh(v2));
      o.message = "v2";
      o.all = true;
      api.time("vcs::create_commit(all)  [v2, one vertex moved]", [&] { vcs::create_commit(repo, o); });
    }
    fs::remove_all(dir);

    // First version, as add does it (read_work_file, then MeshChain::store).
    dir = bench::make_temp_dir("mvcs-bench-phases");
    auto repo = vcs::Repository::init(dir);
    std::string bytes = first.time("read file", [&] { return vcs::read_file(mesh_path); });
    core::Mesh m1 = first.time("parse OBJ (core::read_mesh)", [&] {
      return core::read_mesh(bytes, core::MeshFormat::Obj, "part.obj");
    });
    objects::ObjectId c1 = first.time("content id (encode_snapshot + SHA-256)", [&] {
      return objects::mesh_content_id(m1);
    });
    objects::MeshDelta d1 = first.time("compute_delta(empty -> v1)", [&] {
      return objects::compute_delta(nullptr, m1, std::nullopt, 0);
    });
    d1.result = c1;
    std::string e1 = first.time("encode_delta", [&] { return objects::encode_delta(d1); });
    objects::ObjectId id1;
    {
      vcs::RepoTransaction t(repo, true);
      id1 = first.time("ObjectStore::put (SHA-256 + zstd-3 + LMDB put)", [&] {
        return t.store.put(objects::ObjectType::MeshDelta, e1);
      });
      first.time("LMDB commit", [&] { t.commit(); });
    }

    // Second version after a one-vertex edit, as commit -a does it.
    std::string bytes2 = core::write_mesh(v2);
    core::Mesh m2 = second.time("parse OBJ (core::read_mesh)", [&] {
      return core::read_mesh(bytes2, core::MeshFormat::Obj, "part.obj");
    });
    objects::ObjectId c2 = second.time("content id (encode_snapshot + SHA-256)", [&] {
      return objects::mesh_content_id(m2);
    });
    {
      vcs::RepoTransaction t(repo, true);
      vcs::StoredObject so = second.time("load base: read + zstd decompress", [&] { return t.store.read(id1); });
      objects::MeshDelta bd = second.time("load base: decode_delta", [&] { return objects::decode_delta(so.bytes); });
      core::Mesh parent = second.time("load base: apply_delta", [&] { return objects::apply_delta(nullptr, bd); });
      second.time("load base: MeshChain::load total (fresh chain)", [&] {
        vcs::MeshChain chain(t.store, repo.settings());
        return chain.load(id1);
      });
      second.time("delta_summary(base) (reads the delta prefix)", [&] { return t.store.delta_summary(id1); });
      objects::MeshDelta d2 = second.time("compute_delta(v1 -> v2) total", [&] {
        return objects::compute_delta(&parent, m2, id1, 1);
      });
      d2.result = c2;
      std::string e2 = second.time("encode_delta", [&] { return objects::encode_delta(d2); });
      second.time("ObjectStore::put", [&] { return t.store.put(objects::ObjectType::MeshDelta, e2); });
      if (run == 0) std::printf("  (v2 delta: %zu bytes before compression)\n", e2.size());
    }

    // Checkout of v1, as restore does it.
    {
      vcs::RepoTransaction t(repo, false);
      auto m = out.time("MeshChain::load(v1) (fresh chain)", [&] {
        vcs::MeshChain chain(t.store, repo.settings());
        return chain.load(id1);
      });
      std::string text = out.time("write OBJ (core::write_mesh)", [&] { return core::write_mesh(deref(m)); });
      out.time("write_file_atomic (write + fsync + rename)", [&] {
        vcs::write_file_atomic(dir / "restored.obj", text, false);
      });
    }
    fs::remove_all(dir);
  }
  api.print("library API calls, in-process (median):");
  first.print("first version (`add`), by phase (median):");
  second.print("second version (`commit -a` after a one-vertex edit), by phase (median):");
  out.print("checkout (`restore`) of the first version, by phase (median):");
  (void)original;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path cli = bench::default_cli(argc > 1 ? argv[1] : nullptr);
  fs::path mesh_path = argc > 2 && *argv[2] ? fs::absolute(argv[2])
                                : bench::shared_data() / "meshes" / "derived_ogre_subdiv1.obj";
  int runs = argc > 3 ? std::max(1, std::atoi(argv[3])) : 5;
  if (!fs::exists(cli)) {
    std::fprintf(stderr, "no mvcs binary at %s (pass it as the first argument)\n", cli.c_str());
    return 1;
  }
  bench::set_identity();

  const std::string bytes = bench::read_all(mesh_path);
  const core::Mesh original = core::read_mesh(bytes, core::MeshFormat::Obj, mesh_path.string());
  const core::Mesh v2 = edited(original, 12345);
  const std::string v2_text = core::write_mesh(v2);

  std::printf("bench_commit_checkout: %s %s %s %d\n", argv[0], cli.c_str(), mesh_path.c_str(), runs);
  std::printf("mesh      %s: %.2f MB, %zu vertices, %zu faces, %zu corners\n", mesh_path.filename().c_str(),
              bytes.size() / 1e6, original.vertex_count(), original.face_count(), original.corner_count());
  std::printf("cli       %s\n", cli.c_str());
  std::printf("runs      %d (each in a fresh repository under %s)\n", runs,
              std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp");
  std::printf("load avg %s (2-core machine)\n\n", bench::load_average().c_str());

  Series add, commit, first, restore, edit, sw_base, sw_main, sw_clean;
  std::string store_after_v1, store_after_v2;
  for (int run = 0; run < runs; ++run) {
    fs::path dir = bench::make_temp_dir("mvcs-bench-cc");
    const std::string c = cli.string();
    bench::run_ok({c, "init"}, dir);
    fs::copy_file(mesh_path, dir / "part.obj");
    auto a = bench::run_ok({c, "add", "part.obj"}, dir);
    auto b = bench::run_ok({c, "commit", "-m", "v1"}, dir);
    add.add(a);
    commit.add(b);
    first.s.push_back(a.seconds + b.seconds);
    first.cpu.push_back(a.cpu_seconds + b.cpu_seconds);
    first.rss.push_back(std::max(a.max_rss_kb, b.max_rss_kb));
    store_after_v1 = bench::du_sb(dir / ".mvcs");
    bench::run_ok({c, "branch", "base"}, dir);

    fs::remove(dir / "part.obj");
    restore.add(bench::run_ok({c, "restore", "part.obj"}, dir));
    check_mesh(dir / "part.obj", original, "restore");

    bench::write_all(dir / "part.obj", v2_text);
    edit.add(bench::run_ok({c, "commit", "-a", "-m", "v2"}, dir));
    store_after_v2 = bench::du_sb(dir / ".mvcs");

    sw_base.add(bench::run_ok({c, "switch", "base"}, dir));
    check_mesh(dir / "part.obj", original, "switch base");
    sw_main.add(bench::run_ok({c, "switch", "main"}, dir));
    check_mesh(dir / "part.obj", v2, "switch main");
    std::this_thread::sleep_for(std::chrono::milliseconds(2100));
    bench::run_ok({c, "add", "part.obj"}, dir);  // refreshes the entry's stat data
    sw_clean.add(bench::run_ok({c, "switch", "base"}, dir));
    check_mesh(dir / "part.obj", original, "switch base (clean)");
    fs::remove_all(dir);
    std::printf("  run %d: add %.3f  commit %.3f  restore %.3f  commit -a %.3f  switch base %.3f  switch main %.3f"
                "  switch (clean) %.3f s\n",
                run + 1, a.seconds, b.seconds, restore.s.back(), edit.s.back(), sw_base.s.back(), sw_main.s.back(),
                sw_clean.s.back());
  }

  std::printf("\nCLI wall time, median of %d runs (peak RSS: largest over the runs):\n", runs);
  print_row("add", "mvcs add part.obj", add, 0);
  print_row("commit", "mvcs commit -m v1", commit, 0);
  print_row("add+commit", "(a) first version: add + commit, summed per run", first, kTargetFirstCommit);
  print_row("restore", "(b) rm part.obj && mvcs restore part.obj   (writes v1)", restore, kTargetCheckout);
  print_row("commit -a", "(c) one vertex moved: mvcs commit -a -m v2", edit, 0);
  print_row("switch base", "mvcs switch base   (v2 -> v1, writes the mesh)", sw_base, kTargetCheckout);
  print_row("switch main", "mvcs switch main   (v1 -> v2: v1 + delta)", sw_main, kTargetCheckout);
  print_row("switch (clean)", "sleep 2.1; mvcs add part.obj; mvcs switch base   (v2 -> v1, index entry fresh)",
            sw_clean, kTargetCheckout);
  std::printf("  .mvcs after v1: %s bytes, after v2: %s bytes (du -sb, last run)\n", store_after_v1.c_str(),
              store_after_v2.c_str());

  std::printf("\nWhere the time goes (library API, in-process, median of %d):\n", runs);
  profile(mesh_path, original, v2, runs);
  std::printf("\nload avg at end: %s\n", bench::load_average().c_str());
  std::printf("peak RSS of this program: %.1f MB\n", bench::self_max_rss_kb() / 1024.0);
  return 0;
}
