// `mvcs cherry-pick REV...`: applies the change each commit made (against its parent) to
// HEAD, one new commit per REV, with the merge core: a three-way merge (vcs/ops/Merge.h,
// merge_three_way) whose base is REV's parent, ours HEAD and theirs REV, so a mesh commit
// lands on a changed mesh region by region and its conflicts stop the pick exactly as a
// merge stops (the merge state records the pick: `resolve`, `add`, then `cherry-pick
// --continue` or `commit`; `cherry-pick --abort` restores HEAD, index and work files).
//
// The new commit has HEAD as its only parent, REV's author and message, and the given
// committer. Refused as merge refuses (staged changes, local changes in the way, a merge
// or pick in progress), and for a merge commit (Error(Refused)) and an unborn HEAD
// (Error(BadRevision)). REVs are picked in order; the first that stops ends the run.
#pragma once

#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/ops/Merge.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct PickResult {
  objects::ObjectId picked;
  std::string subject;  // the first line of its message
  MergeResult merged;   // Merged (the new commit in .commit), Conflicted, or UpToDate (empty)
};

struct CherryPickResult {
  std::vector<PickResult> picks;             // the commits picked, the last possibly stopped
  std::vector<objects::ObjectId> remaining;  // not attempted after a stop
  bool stopped() const { return !picks.empty() && picks.back().merged.kind != MergeResult::Kind::Merged; }
};

// Picks `revs` in order onto HEAD; options.author is unused (REV's author is kept).
CherryPickResult cherry_pick(Repository& repo, const std::vector<std::string>& revs, const MergeOptions& options,
                             Progress* progress = nullptr);

}  // namespace mvcs::vcs
