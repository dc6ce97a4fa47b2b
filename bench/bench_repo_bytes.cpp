// Helper for bench_storage.sh: what a repository stores, by table and object type.
//
// Usage: bench_repo_bytes [DIR] [--total | --split]
//   DIR     a work tree or any directory inside one (default .)
//   --total print only the sum of stored value sizes (Objects + Packs + Keyframes), in bytes
//   --split print one line: value bytes of snapshots (keyframes of older repositories),
//           deltas (keyframes now among them), trees, commits, blobs+tags, the
//           Keyframes table, and the total
//
// Opens the repository through the library (vcs::Repository::open, begin(false)) and
// sums the value sizes of Table::Objects (per object type), Table::Packs (packed objects
// by their share of their block) and Table::Keyframes; keys
// (32-byte ids) are counted apart. These are the bytes mvcs keeps, without the LMDB
// page and B-tree overhead that `du` of .mvcs includes.
#include <cstdio>
#include <cstring>
#include <map>
#include <string>

#include "objects/ObjectType.h"
#include "vcs/repo/Repository.h"
#include "vcs/store/ObjectStore.h"

int main(int argc, char** argv) {
  using namespace mvcs;
  std::string dir = ".";
  bool total_only = false, split = false;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--total") == 0) total_only = true;
    else if (std::strcmp(argv[i], "--split") == 0) split = true;
    else dir = argv[i];
  }
  try {
    auto repo = vcs::Repository::open(dir);
    auto txn = repo.begin(false);
    std::map<int, std::pair<uint64_t, uint64_t>> by_type;  // type -> (count, value bytes)
    uint64_t values = 0, keys = 0, objects = 0, kf = 0, kf_values = 0, kf_keys = 0;
    txn->scan(vcs::Table::Objects, "", [&](std::string_view k, std::string_view v) {
      values += v.size();
      keys += k.size();
      ++objects;
      auto& e = by_type[v.size() > 1 ? uint8_t(v[1]) : 0];
      ++e.first;
      e.second += v.size();
      return true;
    });
    // Packed objects (vcs/store/ObjectPack.h) count their share of their block; the rest
    // of the Packs table (the index, rounding) is counted with no type.
    vcs::ObjectStore store(*txn);
    const vcs::ObjectPack& pack = store.pack();
    uint64_t packs = pack.stored_bytes(), shared = 0;
    pack.for_each([&](const objects::ObjectId& id, const vcs::StoredObject& o) {
      auto& e = by_type[int(o.type)];
      size_t n = pack.stored_size(id);
      ++e.first;
      e.second += n;
      shared += n;
      ++objects;
      return true;
    });
    by_type[0].second += packs - shared;
    values += packs;
    txn->scan(vcs::Table::Keyframes, "", [&](std::string_view k, std::string_view v) {
      ++kf;
      kf_values += v.size();
      kf_keys += k.size();
      return true;
    });
    if (split) {
      auto bytes = [&](objects::ObjectType t) {
        auto it = by_type.find(int(t));
        return (unsigned long long)(it == by_type.end() ? 0 : it->second.second);
      };
      std::printf("%llu %llu %llu %llu %llu %llu %llu\n", bytes(objects::ObjectType::MeshSnapshot),
                  bytes(objects::ObjectType::MeshDelta), bytes(objects::ObjectType::Tree),
                  bytes(objects::ObjectType::Commit),
                  bytes(objects::ObjectType::Blob) + bytes(objects::ObjectType::Tag) + bytes(objects::ObjectType(0)),
                  (unsigned long long)kf_values,
                  (unsigned long long)(values + kf_values));
      return 0;
    }
    if (total_only) {
      std::printf("%llu\n", (unsigned long long)(values + kf_values));
      return 0;
    }
    std::printf("objects    %llu, value bytes %llu, key bytes %llu\n", (unsigned long long)objects,
                (unsigned long long)values, (unsigned long long)keys);
    for (const auto& [t, e] : by_type) {
      auto type = objects::type_from_byte(uint8_t(t));
      std::printf("  %-8s %6llu objects %12llu bytes\n",
                  type ? std::string(objects::type_name(*type)).c_str() : "?", (unsigned long long)e.first,
                  (unsigned long long)e.second);
    }
    std::printf("keyframes  %llu, value bytes %llu, key bytes %llu\n", (unsigned long long)kf,
                (unsigned long long)kf_values, (unsigned long long)kf_keys);
    std::printf("total      %llu value bytes (Objects + Packs + Keyframes)\n", (unsigned long long)(values + kf_values));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_repo_bytes: %s\n", e.what());
    return 1;
  }
  return 0;
}
