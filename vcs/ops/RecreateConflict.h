// `mvcs checkout --merge PATH` (git's `checkout -m`): during a merge, puts a path back in
// the conflicted state the merge left it in, so that a resolution can be redone.
//
// For each path, unmerged or settled (resolve, add, rm) in the merge in progress
// (vcs/store/MergeState.h): the index gets ours' version back, the work file is written
// again as the merge wrote it (a mesh merged again with every conflict pending, both sides
// shown as vcs/ops/ConflictedMesh.h says; a content conflict with PATH.theirs beside it;
// a changed/deleted conflict with the changed side), and the path is unmerged again with
// no choices. Local changes to the work file are overwritten, as in git.
// Errors: Error(Refused) without a merge in progress; Error(NotFound), before anything is
// written, for a path that had no conflict in this merge. One transaction.
#pragma once

#include <string>
#include <vector>

#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

void recreate_conflicts(Repository& repo, const std::vector<std::string>& paths);

}  // namespace mvcs::vcs
