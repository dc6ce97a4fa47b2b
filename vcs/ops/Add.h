// `mvcs add`: stage the current content of work files.
#pragma once

#include <string>
#include <vector>

#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct AddResult {
  std::vector<std::string> staged;   // paths whose staged content changed
  std::vector<std::string> removed;  // tracked paths gone from the work tree, now unstaged
  std::vector<std::string> resolved; // unmerged paths of a merge in progress, now settled
};

// Stages every file at or below each repo path ("" is the whole work tree), and stages
// the deletion of tracked files that are gone. One transaction: on any error (a mesh
// that does not parse, a path that matches nothing) nothing is staged.
// Untracked files that .mvcsignore ignores are skipped (vcs/worktree/IgnoreRules.h); naming one
// raises Error(Refused) unless `force`. During a merge (vcs/ops/Merge.h), staging an unmerged
// path settles it, and the merge's PATH.theirs files are skipped unless named.
AddResult add(Repository& repo, const std::vector<std::string>& paths, Progress* progress = nullptr,
              bool force = false);

}  // namespace mvcs::vcs
