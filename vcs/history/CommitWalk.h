// Ancestry: the one walk over commits' parent links that merge, branch, fetch, push and
// serve ask "is A in B's history?" with.
//
// Both functions read commits through `store` (inside the caller's transaction) and
// never write. A parent that is missing from the store, or is not a commit, ends its
// line of the walk: a shallow or broken history answers "not reachable" rather than
// failing (fsck is what reports the hole).
#pragma once

#include <set>

#include "objects/ObjectId.h"
#include "vcs/store/ObjectStore.h"

namespace mvcs::vcs {

// `from` and every commit reachable from it through parent links.
std::set<objects::ObjectId> ancestors(const ObjectStore& store, const objects::ObjectId& from);

// Whether `ancestor` is `descendant` or reachable from it (git merge-base --is-ancestor).
bool reaches(const ObjectStore& store, const objects::ObjectId& descendant, const objects::ObjectId& ancestor);

}  // namespace mvcs::vcs
