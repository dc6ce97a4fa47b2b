#include "vcs/worktree/MergeSideFiles.h"

#include "core/merge/ConflictSides.h"
#include "vcs/store/MergeState.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

std::vector<std::string> settle_unmerged(Transaction& txn, const std::filesystem::path& work_tree,
                                         const std::set<std::string>& paths) {
  std::vector<std::string> settled;
  for (const UnmergedPath& u : drop_unmerged(txn, paths)) {
    settled.push_back(u.path);
    for (const std::string& f : side_files(u)) {
      std::error_code ec;
      if (std::filesystem::exists(std::filesystem::symlink_status(work_tree / f, ec))) remove_work_file(work_tree, f);
    }
  }
  return settled;
}

std::string unsettled_conflicts(const UnmergedPath& u, const std::filesystem::path& work_tree, const core::Mesh* mesh) {
  std::string why;
  if (mesh)
    for (const auto& g : core::merge::conflict_groups(*mesh))
      if (g.both())
        why += "\t" + u.path + ": conflict " + std::to_string(g.number) + " still has both sides (" +
               std::to_string(g.ours_faces) + " faces in group " + core::merge::conflict_group_name(g.number, core::merge::Side::Ours) +
               ", " + std::to_string(g.theirs_faces) + " in " + core::merge::conflict_group_name(g.number, core::merge::Side::Theirs) + ")\n";
  for (const std::string& f : u.conflict_files) {
    std::error_code ec;
    if (std::filesystem::exists(std::filesystem::symlink_status(work_tree / f, ec)))
      why += "\t" + u.path + ": theirs' side of a conflict is still in " + f + "\n";
  }
  return why;
}

}  // namespace mvcs::vcs
