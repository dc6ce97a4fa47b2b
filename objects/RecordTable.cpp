#include "objects/RecordTable.h"

#include <unordered_map>

namespace mvcs::objects {

std::vector<uint32_t> match_records(const RecordTable& parent, const RecordTable& child) {
  constexpr uint32_t kNone = UINT32_MAX;
  const size_t np = parent.size(), nc = child.size();
  std::vector<uint32_t> match(nc, kNone);
  if (np == 0 || nc == 0) return match;

  // Equal parent records chain through `next` in increasing order; `head` is the first
  // one not yet used, so a lookup skips used records at most once each overall.
  std::unordered_map<std::string_view, uint32_t> head;
  head.reserve(np);
  std::vector<uint32_t> next(np, kNone);
  {
    std::unordered_map<std::string_view, uint32_t> last;
    last.reserve(np);
    for (uint32_t p = 0; p < np; ++p) {
      auto [it, fresh] = last.try_emplace(parent[p], p);
      if (fresh) head.emplace(parent[p], p);
      else { next[it->second] = p; it->second = p; }
    }
  }
  std::vector<bool> used(np, false);
  uint32_t prev = kNone;
  for (uint32_t c = 0; c < nc; ++c) {
    std::string_view rec = child[c];
    if (prev != kNone && prev + 1 < np && !used[prev + 1] && parent[prev + 1] == rec) {
      match[c] = prev = prev + 1;
      used[prev] = true;
      continue;
    }
    auto it = head.find(rec);
    prev = kNone;
    if (it == head.end()) continue;
    uint32_t p = it->second;
    while (p != kNone && used[p]) p = next[p];
    it->second = p;
    if (p == kNone) continue;
    used[p] = true;
    match[c] = prev = p;
  }
  return match;
}

}  // namespace mvcs::objects
