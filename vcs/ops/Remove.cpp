#include "vcs/ops/Remove.h"

#include <set>

#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/store/MergeState.h"
#include "vcs/worktree/MergeSideFiles.h"
#include "vcs/worktree/PathSpec.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

std::vector<std::string> remove(Repository& repo, const std::vector<std::string>& specs, const RemoveOptions& o) {
  RepoTransaction t(repo, true);
  FlatTree head = read_commit_files(t.store, t.refs.resolve(kHead));
  auto index = t.index.all();
  std::vector<std::string> removed;
  // An unmerged path's work file is the merge's, not local changes; one ours deleted is
  // not in the index at all.
  std::set<std::string> unmerged;
  if (auto state = read_merge_state(*t.txn))
    for (const auto& u : state->unmerged) unmerged.insert(u.path);
  for (const std::string& spec : specs) {
    bool matched = false;
    for (const std::string& path : unmerged)
      if (!index.count(path) && path_matches(path, spec)) {
        matched = true;
        removed.push_back(path);
      }
    for (const auto& [path, e] : index) {
      if (!path_matches(path, spec)) continue;
      matched = true;
      if (!o.force && !unmerged.count(path)) {
        auto h = head.find(path);
        bool staged = h == head.end() || h->second.id != e.id;
        WorkState w = compare_work_file(repo.work_tree(), path, e);
        if (w == WorkState::Modified && (!o.cached || staged))
          throw Error(ErrorCode::Refused, "'" + path + "' has local modifications (use --cached to keep the file, or -f to force removal)");
        if (staged && !o.cached && w != WorkState::Deleted)
          throw Error(ErrorCode::Refused, "'" + path + "' has changes staged in the index (use --cached to keep the file, or -f to force removal)");
      }
      t.index.remove(path);
      removed.push_back(path);
    }
    if (!matched) throw Error(ErrorCode::NotFound, "pathspec '" + spec + "' did not match any tracked files");
  }
  settle_unmerged(*t.txn, repo.work_tree(), std::set<std::string>(removed.begin(), removed.end()));
  t.commit();
  if (!o.cached)
    for (const std::string& path : removed) {
      std::error_code ec;
      if (std::filesystem::exists(std::filesystem::symlink_status(repo.work_tree() / path, ec)))
        remove_work_file(repo.work_tree(), path);
    }
  return removed;
}

}  // namespace mvcs::vcs
