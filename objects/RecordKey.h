// Keys that stand for byte records (a face's, a vertex's), and matching by them.
//
// A key is the XXH3-128 digest of the record. Matching treats equal keys as equal
// records; nothing stored depends on that being exact (a copied face is verified index by
// index, see MeshDelta), only which faces count as unchanged, with a collision chance of
// about 2^-90 for two million-face meshes.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace mvcs::objects {

struct RecordKey {
  uint64_t low = 0, high = 0;
  bool operator==(const RecordKey&) const = default;
};

RecordKey record_key(std::string_view record);

// For each child key, the index of an equal parent key or UINT32_MAX. Each parent index
// is used at most once and every key is matched as often as both sides have it. Records
// that kept their order pair up in order, so unchanged stretches come out as few long
// runs, in time linear in the sizes plus a hash map over only the unpaired records.
std::vector<uint32_t> match_records(const std::vector<RecordKey>& parent, const std::vector<RecordKey>& child);

}  // namespace mvcs::objects
