#include "vcs/history/CommitWalk.h"

#include <vector>

namespace mvcs::vcs {
using objects::ObjectId;

namespace {

// Visits `from` and its ancestors depth first until `stop` returns true; returns whether
// it did.
template <class Stop>
bool walk(const ObjectStore& store, const ObjectId& from, std::set<ObjectId>& seen, Stop stop) {
  std::vector<ObjectId> stack{from};
  seen.insert(from);
  while (!stack.empty()) {
    ObjectId id = stack.back();
    stack.pop_back();
    if (stop(id)) return true;
    if (store.type_of(id) != objects::ObjectType::Commit) continue;
    for (const auto& p : store.commit(id).parents)
      if (seen.insert(p).second) stack.push_back(p);
  }
  return false;
}

}  // namespace

std::set<ObjectId> ancestors(const ObjectStore& store, const ObjectId& from) {
  std::set<ObjectId> seen;
  walk(store, from, seen, [](const ObjectId&) { return false; });
  return seen;
}

bool reaches(const ObjectStore& store, const ObjectId& descendant, const ObjectId& ancestor) {
  std::set<ObjectId> seen;
  return walk(store, descendant, seen, [&](const ObjectId& id) { return id == ancestor; });
}

}  // namespace mvcs::vcs
