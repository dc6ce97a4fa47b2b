#include "vcs/history/MergeBase.h"

#include "vcs/history/CommitWalk.h"

#include <set>
#include <vector>

namespace mvcs::vcs {
using objects::ObjectId;


std::optional<ObjectId> merge_base(const ObjectStore& store, const ObjectId& a, const ObjectId& b) {
  std::set<ObjectId> of_a = ancestors(store, a);
  if (of_a.count(b)) return b;
  std::set<ObjectId> common;
  for (const ObjectId& id : ancestors(store, b))
    if (of_a.count(id)) common.insert(id);
  if (common.empty()) return std::nullopt;
  // Every strict ancestor of a common ancestor is redundant; one shared walk finds them all.
  std::set<ObjectId> redundant;
  std::vector<ObjectId> stack;
  for (const ObjectId& c : common)
    for (const auto& p : store.commit(c).parents)
      if (redundant.insert(p).second) stack.push_back(p);
  while (!stack.empty()) {
    ObjectId id = stack.back();
    stack.pop_back();
    for (const auto& p : store.commit(id).parents)
      if (redundant.insert(p).second) stack.push_back(p);
  }
  std::optional<ObjectId> best;
  int64_t best_time = 0;
  for (const ObjectId& c : common) {
    if (redundant.count(c)) continue;
    int64_t time = store.commit(c).committer.time;
    if (!best || time > best_time) best = c, best_time = time;
  }
  return best;
}

}  // namespace mvcs::vcs
