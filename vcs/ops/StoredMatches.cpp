#include "vcs/ops/StoredMatches.h"

#include <sstream>

#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/ContentHash.h"
#include "objects/CorruptObject.h"

namespace mvcs::vcs {
namespace {

constexpr std::string_view kPrefix = "compare-match/";
constexpr std::string_view kVersion = "mvcs crosscomp match 1";

}  // namespace

std::string compare_options_text(const core::crosscomp::CrossCompOptions& o) {
  std::ostringstream s;
  s.precision(17);
  for (const auto* m : {&o.intra, &o.inter})
    s << m->iterations << ' ' << m->backtrack_ratio << ' ' << m->geometric_weight << ' ' << m->geometric_decay << ' '
      << m->knn << ' ' << m->max_seed_normal_term << ' ' << m->max_turn << ' ' << m->translation_tolerance << ' '
      << m->topology_seeds << ' ' << m->colour_rounds << ' ' << m->absolute_normals << ' ' << m->final_free_pass
      << '\n';
  const auto& d = o.distance;
  s << d.unmatched_weight << ' ' << d.geometric_weight << ' ' << d.adjacency_weight << ' ' << d.faces_only << ' '
    << d.absolute_normals << ' ' << o.align_timelines << ' ' << o.max_aligned_matches << '\n';
  return s.str();
}

std::string StoredMatches::key(core::crosscomp::SnapshotRef a, core::crosscomp::SnapshotRef b, bool inter) const {
  std::string text = std::string(kVersion) + '\n' + (inter ? "inter\n" : "intra\n") + options_ +
                     meshes_[a.workflow][a.snapshot].hex() + ' ' + meshes_[b.workflow][b.snapshot].hex();
  return std::string(kPrefix) + objects::sha256(text).hex();
}

std::optional<std::vector<int32_t>> StoredMatches::find(core::crosscomp::SnapshotRef a,
                                                        core::crosscomp::SnapshotRef b, bool inter) {
  const std::string k = key(a, b, inter);
  auto bytes = t_.txn->get(Table::State, k);
  if (!bytes) return std::nullopt;
  try {
    objects::ByteReader r(*bytes, "compare match");
    if (r.str() != kVersion) return std::nullopt;
    std::vector<int32_t> map(r.count(bytes->size()));
    for (int32_t& f : map) {
      uint64_t v = r.varint();
      if (v > uint64_t(INT32_MAX)) return std::nullopt;
      f = int32_t(v) - 1;
    }
    r.expect_done();
    found_keys_.insert(k);
    return map;
  } catch (const objects::CorruptObject&) {
    return std::nullopt;
  }
}

void StoredMatches::keep(core::crosscomp::SnapshotRef a, core::crosscomp::SnapshotRef b, bool inter,
                         const std::vector<int32_t>& face_b_to_a) {
  objects::ByteWriter w;
  w.str(kVersion);
  w.varint(face_b_to_a.size());
  for (int32_t f : face_b_to_a) w.varint(uint64_t(int64_t(f) + 1));
  const std::string k = key(a, b, inter);
  t_.txn->put(Table::State, k, w.take());
  found_keys_.erase(k);  // found, but it did not fit
  ++kept_;
}

}  // namespace mvcs::vcs
