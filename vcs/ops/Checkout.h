// Moving the work tree and index: `switch`, `checkout`, `restore`.
//
// Like git, switching refuses when a path it must change has uncommitted changes (staged,
// unstaged, or an untracked file in the way), and carries other local changes along.
// Work files are written to temporaries and renamed into place; the index and HEAD move
// in one transaction after the files are in place, so an interruption leaves HEAD where
// it was and `status` shows what was written.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct SwitchResult {
  objects::ObjectId commit;
  std::optional<objects::ObjectId> previous;  // HEAD before (nullopt: unborn)
  std::optional<std::string> branch;  // nullopt: detached
  size_t files_written = 0, files_removed = 0;
  bool created = false;               // a new branch was made (switch -c)
};

// Switches to branch `name`, or with `detach`, to the commit `name` names.
// With `create`, first makes branch `name` at `start` (default HEAD).
// Raises Error(WouldOverwrite) listing the paths in the way, Error(NotFound) etc.
// The reflog says git's "checkout: moving from A to B" (and "branch: Created from START"
// for a new branch), or `reason` for both when given (clone's "clone: from URL").
SwitchResult switch_to(Repository& repo, const std::string& name, bool detach, bool create,
                       const std::optional<std::string>& start, Progress* progress = nullptr,
                       const std::string& reason = {});

// Moves HEAD (its branch, or HEAD itself when detached) from `expected_head` to `target`
// and the work tree and index with it, in one transaction, refusing like switch_to() when
// local changes are in the way, and with Error(RefConflict) when HEAD is not
// `expected_head`. The caller has checked that this is a fast-forward. `reason` is the
// reflog message ("merge feature: Fast-forward").
SwitchResult fast_forward(Repository& repo, const objects::ObjectId& target,
                          const std::optional<objects::ObjectId>& expected_head, Progress* progress = nullptr,
                          const std::string& reason = {});

struct RestoreOptions {
  std::optional<std::string> source;  // a revision; default: the index for the work
                                      // tree, HEAD for the index
  bool staged = false;                // restore the index
  bool worktree = true;               // restore the work tree
};

// Restores the given repo paths (files or directories). Raises Error(NotFound) for a
// path that matches nothing in the source. Returns the restored paths.
std::vector<std::string> restore(Repository& repo, const std::vector<std::string>& paths,
                                 const RestoreOptions& options, Progress* progress = nullptr);

}  // namespace mvcs::vcs
