#include "vcs/ops/Add.h"

#include <map>
#include <set>

#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/worktree/IgnoreRules.h"
#include "vcs/store/MergeState.h"
#include "vcs/worktree/MergeSideFiles.h"
#include "vcs/worktree/PathSpec.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

AddResult add(Repository& repo, const std::vector<std::string>& specs, Progress* progress, bool force) {
  RepoTransaction t(repo, true);
  FlatTree head = read_commit_files(t.store, t.refs.resolve(kHead));
  auto index = t.index.all();
  IgnoreRules ignore = force ? IgnoreRules() : IgnoreRules::load(repo.work_tree());
  std::set<std::string> files;
  std::vector<std::string> named_ignored;
  std::set<std::string> merge_side_files = theirs_files(*t.txn);
  for (const std::string& spec : specs) {
    size_t before = files.size();
    bool matched = false;
    for (const std::string& f : list_work_files(repo.work_tree(), spec)) {
      if (merge_side_files.count(f) && f != spec) continue;  // merge's PATH.theirs, unless named
      if (!index.count(f) && ignore.ignored(f)) {
        // Naming an ignored file (or a directory that is ignored) is an error, as in git;
        // ignored files met below a named directory are just skipped.
        if (!spec.empty() && (f == spec || ignore.ignored(spec, true))) named_ignored.push_back(spec);
        continue;
      }
      files.insert(f);
      matched = true;
    }
    if (!named_ignored.empty() && named_ignored.back() == spec) continue;
    for (const auto& [path, e] : index)
      if (path_matches(path, spec)) {
        files.insert(path);
        matched = true;
      }
    if (!matched && files.size() == before && !spec.empty())
      throw Error(ErrorCode::NotFound, "pathspec '" + spec + "' did not match any files");
  }
  if (!named_ignored.empty()) {
    std::string msg = "the following paths are ignored by one of your .mvcsignore files:\n";
    for (const auto& p : std::set<std::string>(named_ignored.begin(), named_ignored.end())) msg += p + "\n";
    msg += "use -f if you really want to add them";
    throw Error(ErrorCode::Refused, msg);
  }
  for (const std::string& path : files) check_path_length(path);
  std::map<std::string, UnmergedPath> unmerged;
  if (auto merge = read_merge_state(*t.txn))
    for (UnmergedPath& u : merge->unmerged) unmerged.emplace(u.path, std::move(u));
  std::string unsettled;
  AddResult result;
  ProgressScope bar(progress, "Staging", files.size());
  uint64_t done = 0;
  for (const std::string& path : files) {
    bar.advance(++done);
    auto current = index.find(path);
    std::optional<IndexEntry> cur = current == index.end() ? std::nullopt : std::optional(current->second);
    std::optional<WorkFile> loaded;
    auto h = head.find(path);
    WorkState state =
        cur ? compare_work_file(repo.work_tree(), path, *cur, &loaded, true, rebuild_base(t.chain, head, path))
            : WorkState::Modified;
    if (state == WorkState::Deleted) {
      t.index.remove(path);
      result.removed.push_back(path);
      continue;
    }
    auto u = unmerged.find(path);
    if (state == WorkState::Unchanged && !loaded) {
      if (u != unmerged.end()) unsettled += unsettled_conflicts(u->second, repo.work_tree(), nullptr);
      continue;
    }
    if (!loaded) loaded = read_work_file(repo.work_tree(), path);
    if (u != unmerged.end())
      unsettled += unsettled_conflicts(u->second, repo.work_tree(), loaded->mesh ? &*loaded->mesh : nullptr);
    // An unchanged file that had to be re-read gets fresh stat data and nothing else.
    IndexEntry e = stage_file(t.store, t.chain, *loaded, h == head.end() ? std::nullopt : std::optional(h->second), cur);
    t.index.put(path, e);
    if (state != WorkState::Unchanged) result.staged.push_back(path);
  }
  if (!unsettled.empty())
    throw Error(ErrorCode::Conflict,
                "refusing to mark conflicts resolved that the files still show:\n" + unsettled +
                    "hint: delete the side you don't want (or edit both into one) and save, delete the conflict "
                    "files,\nhint: or choose with 'mvcs resolve PATH --ours|--theirs|--conflict N=SIDE'; nothing was staged");
  result.resolved = settle_unmerged(*t.txn, repo.work_tree(), files);
  t.commit();
  return result;
}

}  // namespace mvcs::vcs
