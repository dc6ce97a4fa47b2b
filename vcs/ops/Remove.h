// `mvcs rm`: stop tracking paths, and delete them from the work tree unless `cached`.
#pragma once

#include <string>
#include <vector>

#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct RemoveOptions {
  bool cached = false;  // keep the work files
  bool force = false;   // remove even files with uncommitted changes
};

// Returns the removed paths. Raises Error(NotFound) for a path that matches nothing
// tracked, Error(Refused) for a file with changes that would be lost (as git does).
// The index changes in one transaction; work files are deleted only after it commits.
std::vector<std::string> remove(Repository& repo, const std::vector<std::string>& paths, const RemoveOptions& options);

}  // namespace mvcs::vcs
