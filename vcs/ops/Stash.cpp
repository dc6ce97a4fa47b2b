#include "vcs/ops/Stash.h"

#include <set>

#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/store/MergeState.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/ops/Reset.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkEntry.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
using objects::ObjectId;

namespace {

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::vector<StashEntry> list_in(RepoTransaction& t) {
  std::vector<StashEntry> out;
  std::optional<ObjectId> cur = t.refs.resolve(kStashRef);
  while (cur) {
    objects::Commit c = t.store.commit(*cur);
    out.push_back({out.size(), *cur, first_line(c.message)});
    cur = c.parents.size() > 2 ? std::optional(c.parents[2]) : std::nullopt;
  }
  return out;
}

const StashEntry& entry_at(const std::vector<StashEntry>& list, size_t n) {
  if (n >= list.size())
    throw Error(ErrorCode::NotFound, list.empty() ? "no stash entries" : "stash@{" + std::to_string(n) + "} does not exist (" +
                                                                             std::to_string(list.size()) + " entries)");
  return list[n];
}

// Rewrites the entries newer than n onto the one older than n.
void drop_in(RepoTransaction& t, const std::vector<StashEntry>& list, size_t n) {
  std::optional<ObjectId> below;
  if (n + 1 < list.size()) below = list[n + 1].id;
  for (size_t i = n; i-- > 0;) {
    objects::Commit c = t.store.commit(list[i].id);
    c.parents.resize(2);
    if (below) c.parents.push_back(*below);
    below = t.store.put(objects::ObjectType::Commit, objects::encode_commit(c));
  }
  std::optional<ObjectId> top = list.front().id;
  if (below) t.refs.update(kStashRef, *below, top);
  else t.refs.remove(kStashRef, top);
}

}  // namespace

StashPushResult stash_push(Repository& repo, const std::optional<std::string>& message, const objects::Signature& who) {
  RepoTransaction t(repo, true);
  refuse_during_merge(*t.txn, "stash");
  StashPushResult r;
  std::optional<ObjectId> head = t.refs.resolve(kHead);
  if (!head) throw Error(ErrorCode::BadRevision, "you do not have the initial commit yet");
  objects::Commit hc = t.store.commit(*head);
  FlatTree head_files = read_flat_tree(t.store, hc.tree);
  auto index = t.index.all();
  FlatTree staged, work;
  for (const auto& [p, e] : index) {
    FileEntry f{e.kind, e.executable, e.id, e.content};
    staged[p] = f;
    std::optional<WorkFile> loaded;
    WorkState w = compare_work_file(repo.work_tree(), p, e, &loaded);
    if (w == WorkState::Deleted) continue;
    if (w == WorkState::Modified) {
      if (!loaded) loaded = read_work_file(repo.work_tree(), p);
      IndexEntry s = stage_file(t.store, t.chain, *loaded, find_file(head_files, p), e);
      f = file_entry(s);
    }
    work[p] = f;
  }
  if (staged == head_files && work == head_files) {
    r.nothing = true;
    return r;
  }
  std::string where = t.refs.head_branch_name().value_or("(no branch)");
  std::string msg = message ? "On " + where + ": " + *message
                            : "WIP on " + where + ": " + head->short_hex(7) + " " + first_line(hc.message);
  objects::Commit ic;
  ic.tree = write_flat_tree(t.store, staged);
  ic.parents = {*head};
  ic.author = ic.committer = who;
  ic.message = "index on " + where + ": " + head->short_hex(7) + " " + first_line(hc.message) + "\n";
  ObjectId iid = t.store.put(objects::ObjectType::Commit, objects::encode_commit(ic));
  objects::Commit wc;
  wc.tree = write_flat_tree(t.store, work);
  wc.parents = {*head, iid};
  std::optional<ObjectId> previous = t.refs.resolve(kStashRef);
  if (previous) wc.parents.push_back(*previous);
  wc.author = wc.committer = who;
  wc.message = msg + "\n";
  r.entry = {0, t.store.put(objects::ObjectType::Commit, objects::encode_commit(wc)), msg};
  t.refs.update(kStashRef, r.entry.id, previous);
  // The stash is durable before any work file is replaced: an interruption from here on
  // leaves the changes in the stash, in the work tree, or in both, never in neither.
  t.commit();
  RepoTransaction reset(repo, true);
  if (reset.refs.resolve(kHead) != head || reset.refs.resolve(kStashRef) != r.entry.id)
    throw Error(ErrorCode::RefConflict, "HEAD or the stash moved meanwhile; the changes are saved as " +
                                            r.entry.id.short_hex(7) + " and the work tree was left as it was");
  ResetResult counts;
  reset_index_and_work(repo, reset, head_files, true, counts);
  reset.refs.log_head("reset: moving to HEAD");  // git's stash resets with `reset --hard`
  reset.commit();
  return r;
}

std::vector<StashEntry> stash_list(Repository& repo) {
  RepoTransaction t(repo, false);
  return list_in(t);
}

StashEntry stash_apply(Repository& repo, size_t n, bool drop) {
  RepoTransaction t(repo, true);
  refuse_during_merge(*t.txn, "apply a stash");
  auto list = list_in(t);
  StashEntry e = entry_at(list, n);
  objects::Commit wc = t.store.commit(e.id);
  if (wc.parents.size() < 2) throw Error(ErrorCode::BadInput, "stash@{" + std::to_string(n) + "} is not a stash commit");
  FlatTree base = read_commit_files(t.store, wc.parents[0]);
  FlatTree staged = read_commit_files(t.store, wc.parents[1]);
  FlatTree work = read_flat_tree(t.store, wc.tree);
  FlatTree head = read_commit_files(t.store, t.refs.resolve(kHead));
  auto index = t.index.all();

  std::set<std::string> paths;
  for (const FlatTree* tree : {&base, &staged, &work})
    for (const auto& [p, f] : *tree) paths.insert(p);
  std::vector<std::string> changing, problems;
  for (const std::string& p : paths) {
    auto b = find_file(base, p), i = find_file(staged, p), w = find_file(work, p);
    if (b == i && b == w) continue;
    changing.push_back(p);
    auto h = find_file(head, p);
    if (h != b) {
      problems.push_back(p + " (changed in HEAD since the stash)");
      continue;
    }
    auto it = index.find(p);
    std::optional<FileEntry> idx;
    if (it != index.end()) idx = file_entry(it->second);
    if (idx != h) {
      problems.push_back(p + " (staged changes)");
    } else if (idx) {
      if (compare_work_file(repo.work_tree(), p, it->second) != WorkState::Unchanged) problems.push_back(p + " (local changes)");
    } else {
      FileStat st;
      bool exec;
      if (stat_file(repo.work_tree() / p, st, exec)) problems.push_back(p + " (an untracked file is in the way)");
    }
  }
  if (!problems.empty()) {
    std::string msg = "cannot apply stash@{" + std::to_string(n) + "}; nothing was changed. In the way:\n";
    for (const auto& p : problems) msg += "\t" + p + "\n";
    msg += "commit, stash or reset these first";
    throw Error(ErrorCode::Conflict, msg);
  }
  for (const std::string& p : changing) check_no_symlink_parents(repo.work_tree(), p);
  for (const std::string& p : changing) {
    auto i = find_file(staged, p), w = find_file(work, p);
    std::optional<IndexEntry> written;
    if (w) written = write_work_entry(repo, t.store, t.chain, p, *w);
    else remove_work_file(repo.work_tree(), p);
    if (!i) t.index.remove(p);
    else if (w == i) t.index.put(p, *written);
    else t.index.put(p, entry_without_stat(*i));
  }
  if (drop) drop_in(t, list, n);
  t.commit();
  return e;
}

StashEntry stash_drop(Repository& repo, size_t n) {
  RepoTransaction t(repo, true);
  auto list = list_in(t);
  StashEntry e = entry_at(list, n);
  drop_in(t, list, n);
  t.commit();
  return e;
}

}  // namespace mvcs::vcs
