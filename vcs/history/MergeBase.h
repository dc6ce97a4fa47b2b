// The merge base of two commits: their best common ancestor, as `git merge-base` finds it.
#pragma once

#include <optional>

#include "objects/ObjectId.h"
#include "vcs/store/ObjectStore.h"

namespace mvcs::vcs {

// A common ancestor of `a` and `b` that is not an ancestor of another common ancestor
// (either commit itself when one contains the other). nullopt when the histories share
// nothing. When there are several such (criss-cross histories), the one committed last
// (ties: the smaller id) is taken; git would merge them recursively. Raises
// Error(MissingObject) for a broken history.
std::optional<objects::ObjectId> merge_base(const ObjectStore& store, const objects::ObjectId& a,
                                            const objects::ObjectId& b);

}  // namespace mvcs::vcs
