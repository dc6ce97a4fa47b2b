// Bytes on the wire and time for sharing, against whole-file transfer as Git LFS does it.
//
// Usage (from the build directory):
//   ./bench_share [RUNS] [MESH]
//     RUNS  default 3 clones and 5 pushes (each push a new one-vertex edit)
//     MESH  default DATA/meshes/derived_ogre_subdiv1.obj (496,032 faces)
//
// (a) Clone. A repository gets the boxship workflow's snapshots (DATA/workflows/boxship/
//     *.obj, 307 files) committed one by one as one path, ship.obj (library add +
//     create_commit; not timed). Then RUNS times vcs::clone() of it over a local path
//     into a fresh directory: the served side runs in a thread over a socket pair, so
//     the time covers both ends (advertisement, negotiation, pack writing, receiving,
//     checking every object, rebuilding every mesh version, keyframes, checkout). The
//     bytes are those read from the channel by the client (frames included).
//     Whole-file: each of the 307 files compressed with zstd -3 (ZSTD_compress level 3),
//     as LFS sends a file per version: the sum of the compressed sizes (what a full
//     history fetch moves), the latest file's (what a default LFS clone moves), and the
//     time to compress and decompress all of them (no network: a lower bound).
// (b) Push of a one-vertex edit. The mesh is committed and pushed to a bare hub. Then
//     RUNS times: one vertex moves (positions[3v+k] += up to 0.01, std::mt19937 seed 1,
//     core::write_mesh), add + commit (not timed), then vcs::push() to the hub (timed:
//     both ends, the hub rebuilding and checking the new version). Bytes: written by the
//     client. Whole-file: zstd -3 of the edited file, its size and compress+decompress time.
// Figures are medians.
#include <zstd.h>

#include <cstdio>
#include <random>

#include "bench/bench_util.h"
#include "core/MeshFile.h"
#include "vcs/ops/Add.h"
#include "vcs/remote/Clone.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/remote/Push.h"
#include "vcs/remote/Remotes.h"

namespace {

using namespace mvcs;
namespace fs = std::filesystem;

objects::ObjectId commit_all(vcs::Repository& repo, const std::string& msg) {
  vcs::CommitOptions o;
  o.message = msg;
  o.author = o.committer = {"Bench", "bench@example.com", 1700000000, 0};
  o.all = true;
  return vcs::create_commit(repo, o).id;
}

struct WholeFile {
  uint64_t bytes = 0;
  double seconds = 0;
};

WholeFile zstd3(const std::string& data) {
  auto t0 = std::chrono::steady_clock::now();
  std::string z(ZSTD_compressBound(data.size()), '\0');
  size_t n = ZSTD_compress(z.data(), z.size(), data.data(), data.size(), 3);
  std::string back(data.size(), '\0');
  ZSTD_decompress(back.data(), back.size(), z.data(), n);
  return {n, bench::seconds_since(t0)};
}

std::string kb(double b) {
  char s[64];
  if (b >= 1 << 20) std::snprintf(s, sizeof s, "%.2f MiB", b / (1 << 20));
  else std::snprintf(s, sizeof s, "%.2f KiB", b / 1024);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int runs = argc > 1 ? std::atoi(argv[1]) : 0;
  fs::path data = bench::shared_data();
  fs::path mesh_path = argc > 2 ? fs::path(argv[2]) : data / "meshes/derived_ogre_subdiv1.obj";
  std::printf("bench_share %s %s   (load %s)\n", runs ? argv[1] : "(default runs)", mesh_path.c_str(),
              bench::load_average().c_str());
  fs::path tmp = bench::make_temp_dir("mvcs-bench-share");
  vcs::ConnectOptions connect;

  // ---- (a) clone of the boxship history ----
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(data / "workflows/boxship"))
    if (e.path().extension() == ".obj") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  {
    vcs::Repository src = vcs::Repository::init(tmp / "boxship");
    auto t0 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < files.size(); ++i) {
      fs::copy_file(files[i], tmp / "boxship/ship.obj", fs::copy_options::overwrite_existing);
      vcs::add(src, {"ship.obj"});
      commit_all(src, "step " + std::to_string(i));
    }
    std::printf("source: %zu snapshots committed one by one in %.1f s\n", files.size(), bench::seconds_since(t0));
  }
  std::vector<double> clone_s, clone_bytes;
  uint64_t clone_objects = 0;
  for (int r = 0; r < (runs ? runs : 3); ++r) {
    fs::path dst = tmp / ("clone" + std::to_string(r));
    auto t0 = std::chrono::steady_clock::now();
    vcs::CloneResult c = vcs::clone((tmp / "boxship").string(), dst, false, connect);
    clone_s.push_back(bench::seconds_since(t0));
    clone_bytes.push_back(double(c.fetched.bytes_in + c.fetched.bytes_out));
    clone_objects = c.fetched.pack.objects;
    fs::remove_all(dst);
  }
  uint64_t lfs_all = 0, lfs_last = 0;
  double lfs_s = 0;
  for (const auto& f : files) {
    WholeFile w = zstd3(bench::read_all(f));
    lfs_all += w.bytes;
    lfs_s += w.seconds;
    lfs_last = w.bytes;
  }
  std::printf("\n(a) clone, %zu versions of one path (%zu runs)\n", files.size(), clone_s.size());
  std::printf("  mvcs clone        %10s on the wire (%llu objects)   %.3f s\n", kb(bench::median(clone_bytes)).c_str(),
              (unsigned long long)clone_objects, bench::median(clone_s));
  std::printf("  whole files zstd3 %10s all versions (%.1fx mvcs)   %.3f s to compress+decompress them\n",
              kb(double(lfs_all)).c_str(), double(lfs_all) / bench::median(clone_bytes), lfs_s);
  std::printf("  whole file zstd3  %10s latest version only (default LFS clone: no history)\n",
              kb(double(lfs_last)).c_str());

  // ---- (b) push of one-vertex edits of the big mesh ----
  vcs::Repository a = vcs::Repository::init(tmp / "big");
  fs::copy_file(mesh_path, tmp / "big/m.obj");
  std::string text = bench::read_all(mesh_path);
  core::Mesh mesh = core::read_mesh(text, *core::format_from_path(mesh_path.string()), mesh_path.string());
  vcs::add(a, {"m.obj"});
  commit_all(a, "v0");
  vcs::Repository::init_bare(tmp / "hub");
  vcs::add_remote(a, "origin", (tmp / "hub").string());
  {
    auto t0 = std::chrono::steady_clock::now();
    vcs::PushResult p = vcs::push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect);
    std::printf("\nfirst push of the %zu-face mesh: %s on the wire, %.3f s (whole file zstd3: %s)\n",
                mesh.face_count(), kb(double(p.bytes_out)).c_str(), bench::seconds_since(t0),
                kb(double(zstd3(text).bytes)).c_str());
  }
  std::mt19937 rng(1);
  std::vector<double> push_s, push_bytes, whole_bytes, whole_s;
  for (int r = 0; r < (runs ? runs : 5); ++r) {
    size_t v = std::uniform_int_distribution<size_t>(0, mesh.vertex_count() - 1)(rng);
    int k = std::uniform_int_distribution<int>(0, 2)(rng);
    mesh.positions[3 * v + size_t(k)] += std::uniform_real_distribution<double>(-0.01, 0.01)(rng);
    std::string edited = core::write_mesh(mesh);
    bench::write_all(tmp / "big/m.obj", edited);
    commit_all(a, "edit " + std::to_string(r));
    auto t0 = std::chrono::steady_clock::now();
    vcs::PushResult p = vcs::push(a, "origin", {{"refs/heads/main", "refs/heads/main", false}}, false, connect);
    push_s.push_back(bench::seconds_since(t0));
    push_bytes.push_back(double(p.bytes_out + p.bytes_in));
    WholeFile w = zstd3(edited);
    whole_bytes.push_back(double(w.bytes));
    whole_s.push_back(w.seconds);
  }
  std::printf("\n(b) push of a one-vertex edit (%zu runs)\n", push_s.size());
  std::printf("  mvcs push         %10s on the wire (target < 8 KiB)   %.3f s\n", kb(bench::median(push_bytes)).c_str(),
              bench::median(push_s));
  std::printf("  whole file zstd3  %10s (%.0fx mvcs)   %.3f s to compress+decompress it\n",
              kb(bench::median(whole_bytes)).c_str(), bench::median(whole_bytes) / bench::median(push_bytes),
              bench::median(whole_s));
  fs::remove_all(tmp);
  return 0;
}
