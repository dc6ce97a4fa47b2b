// `mvcs bisect`: finds the first commit where something broke, by binary search over the
// commits reachable from a bad one and from no good one, as git bisect does.
//
// The state (where HEAD was, the bad commit, the good and skipped ones) is a record in
// the store's State table (BISECT_STATE, JSON), written in the same transaction as the
// marks. Each step checks out the candidate that best halves what is left, detached, by
// switch_to() (vcs/ops/Checkout.h), so local changes in the way refuse the step with
// Error(WouldOverwrite): the marks are kept, HEAD and the work tree stay, and the same
// mark can be given again once the changes are out of the way. bisect_reset() switches back to where
// bisect_start() found HEAD and drops the state.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct BisectStep {
  enum class Kind {
    Waiting,      // a bad commit, or a good one, is still to be named
    Testing,      // `commit` is checked out for the next test
    Found,        // `commit` is the first bad commit
    OnlySkipped,  // what is left was skipped: the first bad one is among `suspects`
  } kind = Kind::Waiting;
  bool have_bad = false, have_good = false;  // Waiting: what is known
  objects::ObjectId commit;
  size_t left = 0, steps = 0;  // Testing: revisions left after this one, roughly how many steps
  std::vector<objects::ObjectId> suspects;
};

enum class BisectMark { Good, Bad, Skip };

// Starts bisecting from HEAD (a commit, on a branch or detached), with an optional bad
// revision and good ones. Raises Error(Refused) when a bisect or a merge is in progress,
// Error(BadRevision) for a revision that names no commit.
BisectStep bisect_start(Repository& repo, const std::optional<std::string>& bad, const std::vector<std::string>& good,
                        Progress* progress = nullptr);

// Marks `revs` (none: HEAD) and takes the next step. A bad mark replaces the previous one.
// Raises Error(Refused) when no bisect is in progress, Error(BadInput) when the bad
// commit is reachable from a good one (they are the wrong way round).
BisectStep bisect_mark(Repository& repo, BisectMark mark, const std::vector<std::string>& revs,
                       Progress* progress = nullptr);

// Switches back to where bisect_start() was (a branch name, or a commit id when HEAD was
// detached) and ends the bisect; returns that place. Raises Error(Refused) when none is
// in progress.
std::string bisect_reset(Repository& repo, Progress* progress = nullptr);

bool bisect_in_progress(Repository& repo);

}  // namespace mvcs::vcs
