#include "objects/RecordKey.h"

#include <xxhash.h>

#include <unordered_map>

namespace mvcs::objects {

RecordKey record_key(std::string_view record) {
  XXH128_hash_t h = XXH3_128bits(record.data(), record.size());
  return {h.low64, h.high64};
}

namespace {
struct KeyHash {
  size_t operator()(const RecordKey& k) const { return size_t(k.low); }
};
}  // namespace

std::vector<uint32_t> match_records(const std::vector<RecordKey>& parent, const std::vector<RecordKey>& child) {
  constexpr uint32_t kNone = UINT32_MAX;
  const size_t np = parent.size(), nc = child.size();
  std::vector<uint32_t> match(nc, kNone);
  if (np == 0 || nc == 0) return match;

  // Equal parent keys chain through `next` in increasing order; the map holds each
  // chain's first not-yet-used index (advanced lazily) and its last index while building.
  struct Chain {
    uint32_t head, tail;
  };
  std::unordered_map<RecordKey, Chain, KeyHash> chains;
  chains.reserve(np);
  std::vector<uint32_t> next(np, kNone);
  for (uint32_t p = 0; p < np; ++p) {
    auto [it, fresh] = chains.try_emplace(parent[p], Chain{p, p});
    if (!fresh) {
      next[it->second.tail] = p;
      it->second.tail = p;
    }
  }
  std::vector<bool> used(np, false);
  uint32_t prev = kNone;
  for (uint32_t c = 0; c < nc; ++c) {
    const RecordKey& key = child[c];
    if (prev != kNone && prev + 1 < np && !used[prev + 1] && parent[prev + 1] == key) {
      match[c] = prev = prev + 1;
      used[prev] = true;
      continue;
    }
    prev = kNone;
    auto it = chains.find(key);
    if (it == chains.end()) continue;
    uint32_t p = it->second.head;
    while (p != kNone && used[p]) p = next[p];
    it->second.head = p;
    if (p == kNone) continue;
    used[p] = true;
    match[c] = prev = p;
  }
  return match;
}

}  // namespace mvcs::objects
