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

namespace {

// Keys computed once, when first asked for.
class LazyKeys {
 public:
  LazyKeys(size_t n, const std::function<RecordKey(uint32_t)>& key) : key_(key), keys_(n), known_(n, 0) {}
  const RecordKey& operator[](size_t i) {
    if (!known_[i]) {
      keys_[i] = key_(uint32_t(i));
      known_[i] = 1;
    }
    return keys_[i];
  }

 private:
  const std::function<RecordKey(uint32_t)>& key_;
  std::vector<RecordKey> keys_;
  std::vector<uint8_t> known_;
};

}  // namespace

std::vector<uint32_t> match_records(const std::vector<RecordKey>& parent, const std::vector<RecordKey>& child) {
  return match_records(
      parent.size(), child.size(), [](uint32_t, uint32_t) { return false; },
      [&](uint32_t p) { return parent[p]; }, [&](uint32_t c) { return child[c]; });
}

std::vector<uint32_t> match_records(size_t np, size_t nc, const std::function<bool(uint32_t, uint32_t)>& same,
                                    const std::function<RecordKey(uint32_t)>& parent_key,
                                    const std::function<RecordKey(uint32_t)>& child_key) {
  constexpr uint32_t kNone = UINT32_MAX;
  constexpr size_t kWindow = 16;
  LazyKeys parent(np, parent_key), child(nc, child_key);
  auto equal = [&](size_t c, size_t p) { return same(uint32_t(c), uint32_t(p)) || child[c] == parent[p]; };
  std::vector<uint32_t> match(nc, kNone);
  std::vector<bool> used(np, false);

  // Pass 1 walks both sequences together, as edits keep most of a file's order: equal
  // records pair up; a short insertion or deletion is stepped over by looking a few records
  // ahead on either side; anything else counts as one replaced record on each side.
  size_t i = 0, j = 0;
  while (i < nc && j < np) {
    if (equal(i, j)) {
      match[i++] = uint32_t(j);
      used[j++] = true;
      continue;
    }
    size_t skip_parent = 0, skip_child = 0;
    for (size_t k = 1; k <= kWindow && !skip_parent && !skip_child; ++k) {
      if (j + k < np && equal(i, j + k)) skip_parent = k;
      else if (i + k < nc && equal(i + k, j)) skip_child = k;
    }
    if (skip_parent) j += skip_parent;
    else if (skip_child) i += skip_child;
    else ++i, ++j;
  }

  // Pass 2 pairs what is left by key, wherever it lies, so every key ends up matched
  // min(parent count, child count) times, as the delta rule demands.
  std::unordered_map<RecordKey, std::vector<uint32_t>, KeyHash> spare;
  for (size_t p = np; p-- > 0;)
    if (!used[p]) spare[parent[p]].push_back(uint32_t(p));  // reversed: pop_back gives the lowest
  if (spare.empty()) return match;
  for (size_t c = 0; c < nc; ++c) {
    if (match[c] != kNone) continue;
    auto it = spare.find(child[c]);
    if (it == spare.end() || it->second.empty()) continue;
    match[c] = it->second.back();
    it->second.pop_back();
  }
  return match;
}

}  // namespace mvcs::objects
