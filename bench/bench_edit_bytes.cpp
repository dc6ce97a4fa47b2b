// Bytes added to the repository by each one-vertex edit of a large mesh.
//
// Usage (from the build directory):
//   ./bench_edit_bytes [CLI] [MESH] [EDITS] [SEED]
//     CLI    the mvcs binary (default ./mvcs, else the mvcs next to this program)
//     MESH   default DATA/meshes/derived_ogre_subdiv1.obj (496,032 faces), DATA being
//            $MVCS_SHARED_DATA or the shared/data directory beside the source tree
//     EDITS  default 10
//     SEED   default 1 (std::mt19937; picks the vertices and the offsets)
//
// In a fresh repository it commits the mesh (`mvcs add part.obj; mvcs commit -m v0`) and
// parses it once with core::read_mesh; then EDITS times, each on top of the previous
// one: moves one vertex (a different one each time) by up to 0.01 along one axis
// (positions[3*v+k]), writes the file with core::write_mesh and runs
// `mvcs commit -a -m edit-N`. After each commit it opens
// the repository through the library (vcs::Repository::open, begin(false)) and sums the
// stored value sizes of Table::Objects and Table::Keyframes: the LMDB file grows by
// whole pages, so its size says little about one small commit. `du -sb .mvcs` is
// printed for information. The figure is the median over the edits of the growth of
// that sum; the target is < 4 KB (4096 bytes) per edit.
#include <cstdio>
#include <map>
#include <random>
#include <set>

#include "bench/bench_util.h"
#include "core/MeshFile.h"
#include "objects/ObjectType.h"
#include "vcs/repo/Repository.h"

namespace {

using namespace mvcs;
namespace fs = std::filesystem;

constexpr double kTargetBytes = 4096;

struct Stored {
  uint64_t object_values = 0, object_keys = 0, objects = 0;
  uint64_t keyframe_values = 0, keyframe_keys = 0, keyframes = 0;
  std::map<int, uint64_t> by_type;  // object type byte -> value bytes
  uint64_t values() const { return object_values + keyframe_values; }
};

Stored measure(const fs::path& dir) {
  Stored s;
  auto repo = vcs::Repository::open(dir);
  auto txn = repo.begin(false);
  txn->scan(vcs::Table::Objects, "", [&](std::string_view k, std::string_view v) {
    s.object_values += v.size();
    s.object_keys += k.size();
    ++s.objects;
    s.by_type[v.size() > 1 ? uint8_t(v[1]) : 0] += v.size();
    return true;
  });
  txn->scan(vcs::Table::Keyframes, "", [&](std::string_view k, std::string_view v) {
    s.keyframe_values += v.size();
    s.keyframe_keys += k.size();
    ++s.keyframes;
    return true;
  });
  return s;
}

int64_t type_growth(const Stored& a, const Stored& b, objects::ObjectType t) {
  auto get = [&](const Stored& s) {
    auto it = s.by_type.find(int(t));
    return it == s.by_type.end() ? int64_t(0) : int64_t(it->second);
  };
  return get(b) - get(a);
}

}  // namespace

int main(int argc, char** argv) {
  fs::path cli = bench::default_cli(argc > 1 ? argv[1] : nullptr);
  fs::path mesh_path = argc > 2 && *argv[2] ? fs::absolute(argv[2])
                                : bench::shared_data() / "meshes" / "derived_ogre_subdiv1.obj";
  int edits = argc > 3 ? std::max(1, std::atoi(argv[3])) : 10;
  uint32_t seed = argc > 4 ? uint32_t(std::strtoul(argv[4], nullptr, 10)) : 1;
  if (!fs::exists(cli)) {
    std::fprintf(stderr, "no mvcs binary at %s (pass it as the first argument)\n", cli.c_str());
    return 1;
  }
  bench::set_identity();
  const std::string c = cli.string();

  std::printf("bench_edit_bytes: %s %s %s %d %u\n", argv[0], cli.c_str(), mesh_path.c_str(), edits, seed);
  fs::path dir = bench::make_temp_dir("mvcs-bench-edit");
  bench::run_ok({c, "init"}, dir);
  fs::copy_file(mesh_path, dir / "part.obj");
  bench::run_ok({c, "add", "part.obj"}, dir);
  bench::run_ok({c, "commit", "-m", "v0"}, dir);

  core::Mesh mesh = core::read_mesh(bench::read_all(mesh_path), core::MeshFormat::Obj, mesh_path.string());
  std::printf("mesh      %s: %zu vertices, %zu faces\n", mesh_path.filename().c_str(), mesh.vertex_count(),
              mesh.face_count());
  Stored before = measure(dir);
  std::string du_before = bench::du_sb(dir / ".mvcs");
  std::printf("v0        stored values %llu bytes in %llu objects (+%llu keyframes); du -sb .mvcs %s\n\n",
              (unsigned long long)before.values(), (unsigned long long)before.objects,
              (unsigned long long)before.keyframes, du_before.c_str());

  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> pick(0, mesh.vertex_count() - 1);
  std::uniform_int_distribution<int> axis(0, 2);
  std::uniform_real_distribution<double> offset(-1e-2, 1e-2);
  std::set<size_t> used;

  std::printf("%4s %8s %9s %8s %7s %7s %8s %9s %10s %10s %8s\n", "edit", "vertex", "added B", "delta", "tree",
              "commit", "snapshot", "keyframe", "+keys B", "du -sb", "du grow");
  std::vector<double> growth;
  for (int i = 1; i <= edits; ++i) {
    size_t v;
    do v = pick(rng);
    while (!used.insert(v).second);
    int k = axis(rng);
    mesh.positions[3 * v + size_t(k)] += offset(rng);
    bench::write_all(dir / "part.obj", core::write_mesh(mesh));
    bench::run_ok({c, "commit", "-a", "-m", "edit-" + std::to_string(i)}, dir);
    Stored after = measure(dir);
    std::string du_after = bench::du_sb(dir / ".mvcs");
    int64_t added = int64_t(after.values()) - int64_t(before.values());
    int64_t keys = int64_t(after.object_keys + after.keyframe_keys) - int64_t(before.object_keys + before.keyframe_keys);
    growth.push_back(double(added));
    long long du_grow = std::atoll(du_after.c_str()) - std::atoll(du_before.c_str());
    std::printf("%4d %8zu %9lld %8lld %7lld %7lld %8lld %9lld %10lld %10s %8lld\n", i, v, (long long)added,
                (long long)type_growth(before, after, objects::ObjectType::MeshDelta),
                (long long)type_growth(before, after, objects::ObjectType::Tree),
                (long long)type_growth(before, after, objects::ObjectType::Commit),
                (long long)type_growth(before, after, objects::ObjectType::MeshSnapshot),
                (long long)(after.keyframe_values - before.keyframe_values), (long long)(added + keys),
                du_after.c_str(), du_grow);
    before = after;
    du_before = du_after;
  }
  double m = bench::median(growth);
  std::printf("\nmedian bytes added per one-vertex edit (stored values, Objects + Keyframes), %d edits: %.0f B\n",
              edits, m);
  std::printf("target < %.0f B: ratio %.3f %s\n", kTargetBytes, m / kTargetBytes, m < kTargetBytes ? "OK" : "MISSED");
  double mean = 0;
  for (double g : growth) mean += g;
  mean /= double(growth.size());
  std::printf("mean %.0f B per edit (keyframe snapshots included; a keyframe when rebuilding would copy %d meshes)\n",
              mean, vcs::StoreSettings{}.keyframe_factor);

  // For information: what gc makes of it (recompression at zstd-19, keyframes by rebuild work).
  Stored pre_gc = measure(dir);
  auto gc = bench::run_ok({c, "gc"}, dir);
  Stored post_gc = measure(dir);
  std::printf("after `mvcs gc`: stored values %llu -> %llu bytes, %llu -> %llu keyframes; du -sb .mvcs %s (%.2f s)\n",
              (unsigned long long)pre_gc.values(), (unsigned long long)post_gc.values(),
              (unsigned long long)pre_gc.keyframes, (unsigned long long)post_gc.keyframes,
              bench::du_sb(dir / ".mvcs").c_str(), gc.seconds);
  fs::remove_all(dir);
  return 0;
}
