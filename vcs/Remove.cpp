#include "vcs/Remove.h"

#include "vcs/Error.h"
#include "vcs/FlatTree.h"
#include "vcs/PathSpec.h"
#include "vcs/RepoTransaction.h"
#include "vcs/Staging.h"
#include "vcs/WorkTree.h"

namespace mvcs::vcs {

std::vector<std::string> remove(Repository& repo, const std::vector<std::string>& specs, const RemoveOptions& o) {
  RepoTransaction t(repo, true);
  FlatTree head = read_commit_files(t.store, t.refs.resolve(kHead));
  auto index = t.index.all();
  std::vector<std::string> removed;
  for (const std::string& spec : specs) {
    bool matched = false;
    for (const auto& [path, e] : index) {
      if (!path_matches(path, spec)) continue;
      matched = true;
      if (!o.force) {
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
  t.commit();
  if (!o.cached)
    for (const std::string& path : removed) remove_work_file(repo.work_tree(), path);
  return removed;
}

}  // namespace mvcs::vcs
