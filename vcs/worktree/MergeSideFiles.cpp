#include "vcs/worktree/MergeSideFiles.h"

#include "vcs/store/MergeState.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

std::vector<std::string> settle_unmerged(Transaction& txn, const std::filesystem::path& work_tree,
                                         const std::set<std::string>& paths) {
  std::vector<std::string> settled;
  for (const UnmergedPath& u : drop_unmerged(txn, paths)) {
    settled.push_back(u.path);
    std::error_code ec;
    if (!u.theirs_file.empty() && std::filesystem::exists(std::filesystem::symlink_status(work_tree / u.theirs_file, ec)))
      remove_work_file(work_tree, u.theirs_file);
  }
  return settled;
}

}  // namespace mvcs::vcs
