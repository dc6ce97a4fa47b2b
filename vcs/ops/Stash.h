// `mvcs stash`: set local changes aside as commits, and bring them back.
//
// A stash entry is a commit W whose tree is the work tree's tracked files, with parents
// [B, I] (B: HEAD when stashed; I: a commit of the index, parent B), as git has it, plus a
// third parent: the previous entry, so the entries form a chain from refs/stash (newest,
// stash@{0}) down. Being commits under a ref, entries are kept by gc and checked by fsck.
// Dropping an entry rewrites the newer entries onto the older ones (their ids change;
// their trees do not). Untracked files are not stashed (as git without -u).
//
// Applying entry N puts back, for every path the stash changed against B, its index entry
// (from I) and its work file (from W). It refuses, with Error(Conflict) and nothing
// changed, when such a path has local changes (index or work tree differ from HEAD, or an
// untracked file is in the way), or HEAD changed it since B.
//
// Nothing is lost to an interruption (a kill, Ctrl-C, a full disk): a work file is
// replaced only once the repository durably holds what it held. Pushing commits the
// entry first and then resets the work tree and index in a second transaction; applying
// replaces only files that hold HEAD's content, in one transaction that also drops the
// entry for `pop`, so the entry stays until the files are back.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/Signature.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

inline constexpr std::string_view kStashRef = "refs/stash";

struct StashEntry {
  size_t index = 0;  // N of stash@{N}
  objects::ObjectId id;
  std::string message;  // first line, "WIP on main: abc1234 subject" or "On main: MSG"
};

struct StashPushResult {
  bool nothing = false;  // no local changes: nothing was stashed
  StashEntry entry;
};

// Raises Error(BadRevision) on an unborn branch, Error(BadInput) for a mesh that does not parse.
StashPushResult stash_push(Repository& repo, const std::optional<std::string>& message, const objects::Signature& who);

std::vector<StashEntry> stash_list(Repository& repo);

// Applies stash@{n} (and with `drop`, removes it: `pop`). Raises Error(NotFound) for no
// such entry, Error(Conflict) as above.
StashEntry stash_apply(Repository& repo, size_t n, bool drop);

// Removes stash@{n}. Raises Error(NotFound).
StashEntry stash_drop(Repository& repo, size_t n);

}  // namespace mvcs::vcs
