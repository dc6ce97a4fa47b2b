// Keys that stand for byte records (a face's, a vertex's), and matching by them.
//
// A key is the XXH3-128 digest of the record. Matching treats equal keys as equal
// records; nothing stored depends on that being exact (a copied face is verified index by
// index, see MeshDelta), only which faces count as unchanged, with a collision chance of
// about 2^-90 for two million-face meshes.
#pragma once

#include <cstdint>
#include <functional>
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

// The same matching for records whose keys cost more than a direct look: `same(c, p)`
// compares child record c with parent record p by a cheap check that says yes only for
// equal records (no says nothing), and `parent_key(p)` / `child_key(c)` give keys, which
// are computed only where that check says no and for the records left unpaired. The
// result is match_records()'s over all the keys; an edit that keeps most records in
// place hashes only the few it changed.
std::vector<uint32_t> match_records(size_t parent_count, size_t child_count,
                                    const std::function<bool(uint32_t, uint32_t)>& same,
                                    const std::function<RecordKey(uint32_t)>& parent_key,
                                    const std::function<RecordKey(uint32_t)>& child_key);

}  // namespace mvcs::objects
