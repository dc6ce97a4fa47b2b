// The files a merge in progress writes beside an unmerged path (PATH.theirs, conflict
// files), their removal when the path is settled, and what still shows a conflict.
#pragma once

#include "core/Mesh.h"
#include "vcs/store/MergeState.h"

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

// Why staging unmerged `u` would settle conflicts its files still show, or "" when
// nothing does: a mesh (`mesh`, when it was read) with faces in both sides' groups of a
// conflict (core/merge/ConflictSides.h), or conflict files still in `work_tree`.
std::string unsettled_conflicts(const UnmergedPath& u, const std::filesystem::path& work_tree, const core::Mesh* mesh);

}  // namespace mvcs::vcs
