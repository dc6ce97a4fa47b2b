#include "vcs/ops/Reset.h"

#include <set>

#include "vcs/ops/Checkout.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/store/MergeState.h"
#include "vcs/store/SameFile.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkEntry.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

void reset_index_and_work(Repository& repo, RepoTransaction& t, const FlatTree& target, bool hard,
                          ResetResult& r, Progress* progress) {
  ResetMode mode = hard ? ResetMode::Hard : ResetMode::Mixed;
  {
    auto index = t.index.all();
    std::set<std::string> paths;
    for (const auto& [p, e] : index) paths.insert(p);
    for (const auto& [p, e] : target) paths.insert(p);
    if (mode == ResetMode::Hard) {
      for (const std::string& p : paths) check_no_symlink_parents(repo.work_tree(), p);
      remove_stale_temporaries(repo.work_tree(), std::vector<std::string>(paths.begin(), paths.end()));
    }
    ProgressScope bar(progress, "Resetting", paths.size());
    uint64_t done = 0;
    for (const std::string& p : paths) {
      bar.advance(++done);
      auto it = index.find(p);
      auto want = target.find(p);
      std::optional<IndexEntry> cur = it == index.end() ? std::nullopt : std::optional(it->second);
      if (want == target.end()) {
        t.index.remove(p);
        if (mode == ResetMode::Hard && cur) {
          remove_work_file(repo.work_tree(), p);
          ++r.files_removed;
        }
        continue;
      }
      const FileEntry& f = want->second;
      bool same_content = cur && same_file(t.chain, *cur, f);
      if (mode == ResetMode::Mixed) {
        if (same_content && cur->id == f.id) continue;
        IndexEntry e = entry_without_stat(f);
        // The old stat data still vouches for the file only if it described this content.
        if (same_content) {
          e.stat = cur->stat;
          e.staged_ns = cur->staged_ns;
        }
        t.index.put(p, e);
        continue;
      }
      if (same_content && compare_work_file(repo.work_tree(), p, *cur) == WorkState::Unchanged) {
        if (cur->id != f.id) {
          IndexEntry e = *cur;
          e.id = f.id;
          t.index.put(p, e);
        }
        continue;
      }
      t.index.put(p, write_work_entry(repo, t.store, t.chain, p, f));
      ++r.files_written;
    }
  }
}

ResetResult reset(Repository& repo, const std::string& rev, ResetMode mode, Progress* progress) {
  RepoTransaction t(repo, true);
  ResetResult r;
  r.previous = t.refs.resolve(kHead);
  r.commit = resolve_commit(t.store, t.refs, rev);
  r.subject = reflog_subject(t.store.commit(r.commit).message);
  if (mode != ResetMode::Soft)
    reset_index_and_work(repo, t, read_commit_files(t.store, r.commit), mode == ResetMode::Hard, r, progress);
  t.refs.update_head(r.commit, r.previous, "reset: moving to " + rev);
  clear_merge_state(*t.txn);  // as git: a reset ends a merge in progress
  t.commit();
  return r;
}

bool names_commit(Repository& repo, const std::string& rev) {
  RepoTransaction t(repo, false);
  try {
    resolve_commit(t.store, t.refs, rev);
    return true;
  } catch (const Error& e) {
    if (e.code() != ErrorCode::BadRevision) throw;
    return false;
  }
}

std::vector<std::string> reset_paths(Repository& repo, const std::optional<std::string>& rev,
                                     const std::vector<std::string>& paths) {
  RestoreOptions o;
  o.source = rev;
  o.staged = true;
  o.worktree = false;
  return restore(repo, paths, o);
}

}  // namespace mvcs::vcs
