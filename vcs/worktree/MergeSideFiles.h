// The files a merge in progress writes beside an unmerged path (PATH.theirs), and their
// removal when the path is settled.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "vcs/store/Backend.h"

namespace mvcs::vcs {

// The user settled `paths` by staging them (`add`, `rm`): their unmerged records go and
// the side files merge wrote for them are removed from `work_tree`. Returns the paths
// that were unmerged. Does nothing when no merge is in progress.
std::vector<std::string> settle_unmerged(Transaction& txn, const std::filesystem::path& work_tree,
                                         const std::set<std::string>& paths);

}  // namespace mvcs::vcs
