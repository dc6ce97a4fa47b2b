// `mvcs pull`: fetch, then integrate the fetched head into the current branch.
//
// The two steps are separate: fetch() moves only tracking refs; integrate_fetched_head()
// moves HEAD's branch and the work tree by vcs::merge (vcs/ops/Merge.h): a fast-forward when
// it can, else a three-way merge that commits or stops on conflicts as `mvcs merge` does.
#pragma once

#include <optional>
#include <string>

#include "objects/ObjectId.h"
#include "vcs/remote/Connection.h"
#include "vcs/remote/Fetch.h"
#include "vcs/ops/Merge.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

// Merges `fetched` into HEAD as vcs::merge does, described as the remote-tracking branch
// `what` (e.g. "origin/main") in the merge message.
MergeResult integrate_fetched_head(Repository& repo, const objects::ObjectId& fetched, const std::string& what,
                                   const MergeOptions& merge_options, Progress* progress = nullptr);

struct PullResult {
  FetchResult fetched;
  std::string remote, merge_ref;
  MergeResult integrated;
};

// Pulls `branch` (default: the upstream's merge ref) from `remote` (default: the current
// branch's upstream). With neither given and no upstream configured, raises
// Error(Refused) with git's advice on how to set one.
PullResult pull(Repository& repo, const std::optional<std::string>& remote, const std::optional<std::string>& branch,
                const ConnectOptions& connect, const MergeOptions& merge, Progress* progress = nullptr);

}  // namespace mvcs::vcs
