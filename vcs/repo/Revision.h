// git's revision syntax: names, ids and ancestry suffixes.
//
//   HEAD, @, branch and tag names, tracking branches (origin/main), refs/... full names, full or unique short ids (at least
//   4 hex digits), each followed by any of ~, ~N, ^, ^N (N-th parent; ^0 the commit itself).
//   NAME@{N} (also before the suffixes: HEAD@{1}~2): the value NAME had N moves ago, from its
//   reflog (vcs/store/RefLog.h); NAME is HEAD, @, a branch or a tracking branch; @{N} alone
//   is the current branch's. An N beyond the log raises "log for 'HEAD' only has 3 entries".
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

// The ref whose log NAME@{N} reads for `name`: the current branch (HEAD when detached) for
// "", HEAD for HEAD and @, else the first existing ref of NAME, refs/heads/NAME,
// refs/remotes/NAME. Raises Error(BadRevision) "unknown revision 'REV'" naming `rev`.
std::string log_ref_for(const Refs& refs, std::string_view name, std::string_view rev);

// Any object `rev` names (no suffixes), e.g. for cat-object; short ids allowed.
objects::ObjectId resolve_object(const ObjectStore& store, const Refs& refs, std::string_view rev);

}  // namespace mvcs::vcs
