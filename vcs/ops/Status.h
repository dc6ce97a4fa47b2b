// `mvcs status`: HEAD vs index (staged), index vs work tree (unstaged), untracked files.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/store/MergeState.h"
#include "vcs/history/PathChange.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct Status {
  std::optional<std::string> branch;         // short name; nullopt when detached
  std::optional<objects::ObjectId> head;     // nullopt on an unborn branch
  std::vector<PathChange> staged;            // HEAD -> index
  std::vector<PathChange> unstaged;          // index -> work tree (new_entry holds the
                                             // work file's kind and content id)
  std::vector<std::string> untracked;
  // The same as git lists them by default (its short forms): a directory holding no
  // tracked file once, as "dir/", instead of the files below it.
  std::vector<std::string> untracked_collapsed;
  // A merge in progress (vcs/ops/Merge.h): its unmerged paths are listed here rather than as
  // unstaged changes, and their PATH.theirs files rather than as untracked.
  std::optional<MergeState> merge;
  bool clean() const { return staged.empty() && unstaged.empty() && untracked.empty() && !merge; }
};

// Changes nothing the user sees. Like git status, it refreshes the stat data of entries
// it had to read and found unchanged, so the next status need not read them again.
// With `against_parent`, `staged` compares HEAD's first parent (nothing, for a root
// commit) with the index instead: what `commit --amend` would commit, as its template lists.
Status status(Repository& repo, Progress* progress = nullptr, bool against_parent = false);

}  // namespace mvcs::vcs
