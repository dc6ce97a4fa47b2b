// git's revision syntax: names, ids and ancestry suffixes.
//
//   HEAD, @, branch and tag names, tracking branches (origin/main), refs/... full names, full or unique short ids (at least
//   4 hex digits), each followed by any of ~, ~N, ^, ^N (N-th parent; ^0 the commit itself).
// Annotated tags peel to the commit they tag.
#pragma once

#include <optional>
#include <string_view>

#include "objects/ObjectId.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/store/Refs.h"

namespace mvcs::vcs {

// The commit `rev` names. Raises Error(BadRevision) with git's kind of message.
objects::ObjectId resolve_commit(const ObjectStore& store, const Refs& refs, std::string_view rev);

// Any object `rev` names (no suffixes), e.g. for cat-object; short ids allowed.
objects::ObjectId resolve_object(const ObjectStore& store, const Refs& refs, std::string_view rev);

}  // namespace mvcs::vcs
