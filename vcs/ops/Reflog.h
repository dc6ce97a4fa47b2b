// `mvcs reflog`: reflogs (vcs/store/RefLog.h) read and pruned by the names a user types
// (HEAD, main, origin/main, refs/heads/main; "" the current branch, as git's @{N}).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vcs/repo/Repository.h"
#include "vcs/store/RefLog.h"

namespace mvcs::vcs {

struct ReflogListing {
  std::string ref;                   // the full name whose log this is ("refs/heads/main")
  std::vector<RefLogEntry> entries;  // newest first: entries[N] is NAME@{N}
};

// Raises Error(BadRevision) when `name` names no ref; a ref without a log lists nothing.
ReflogListing read_reflog(Repository& repo, const std::string& name);

// Whether the ref named exactly `name` ("refs/heads/main", "HEAD") has a log, as git's
// `reflog exists` (which takes full names only).
bool reflog_exists(Repository& repo, const std::string& name);

// Removes the entries made before `before` (Unix seconds) from the logs of `names`, or of
// every log when `names` is empty; an emptied log is deleted. Returns how many went. The
// commits they kept become garbage for gc unless something else reaches them.
size_t expire_reflog(Repository& repo, const std::vector<std::string>& names, int64_t before);

// Deletes the entries NAME@{N}, one after another as git does (so `HEAD@{1} HEAD@{1}`
// deletes two). Raises Error(BadRevision) for a selector that is not NAME@{N} or names no
// entry; then nothing is deleted.
void delete_reflog_entries(Repository& repo, const std::vector<std::string>& selectors);

}  // namespace mvcs::vcs
