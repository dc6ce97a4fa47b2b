#include "vcs/ops/Revert.h"

#include <set>

#include "core/Mesh.h"
#include "objects/MeshSnapshot.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/ops/InvertChange.h"
#include "vcs/store/MergeState.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkEntry.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
using objects::EntryKind;

namespace {

}  // namespace

RevertResult revert(Repository& repo, const std::string& rev, const RevertOptions& o) {
  RepoTransaction t(repo, true);
  refuse_during_merge(*t.txn, "revert");
  RevertResult r;
  std::optional<objects::ObjectId> head = t.refs.resolve(kHead);
  if (!head) throw Error(ErrorCode::BadRevision, "HEAD does not point to a commit yet (nothing to revert on)");
  r.reverted = resolve_commit(t.store, t.refs, rev);
  objects::Commit c = t.store.commit(r.reverted);
  if (c.parents.size() > 1)
    throw Error(ErrorCode::Refused, "commit " + r.reverted.short_hex(7) + " is a merge; mvcs revert reverts single-parent commits");
  FlatTree parent = c.parents.empty() ? FlatTree{} : read_commit_files(t.store, c.parents[0]);
  FlatTree child = read_flat_tree(t.store, c.tree);
  FlatTree now = read_commit_files(t.store, head);

  // Like git: no staged changes at all.
  auto index = t.index.all();
  FlatTree staged = staged_files(index);
  if (staged != now)
    throw Error(ErrorCode::WouldOverwrite, "your index has staged changes; commit or reset them before reverting");

  std::set<std::string> paths;
  for (const auto& [p, e] : parent) paths.insert(p);
  for (const auto& [p, e] : child) paths.insert(p);
  FlatTree result = now;
  std::vector<std::string> conflicts, touched;
  for (const std::string& p : paths) {
    auto pe = find_file(parent, p), ce = find_file(child, p), he = find_file(now, p);
    if (pe == ce) continue;
    if (he == ce) {
      if (pe) result[p] = *pe;
      else result.erase(p);
    } else if (he == pe) {
      continue;
    } else if (he && ce && he->kind == EntryKind::Mesh && ce->kind == EntryKind::Mesh &&
               (!pe || pe->kind == EntryKind::Mesh)) {
      core::Mesh empty;
      auto pm = pe ? t.chain.load(pe->id) : nullptr;
      auto cm = t.chain.load(ce->id);
      auto hm = t.chain.load(he->id);
      InvertResult inv = invert_change(pm ? *pm : empty, *cm, *hm, p);
      if (!inv.mesh) {
        conflicts.push_back(inv.why);
        continue;
      }
      r.faces_removed += inv.faces_removed;
      r.faces_restored += inv.faces_restored;
      r.inverted.push_back(p);
      if (!pe && inv.mesh->face_count() == 0) {
        result.erase(p);
      } else {
        objects::ObjectId content = objects::mesh_content_id(*inv.mesh);
        // Undoing the last change of a file gives back the file as it was committed.
        core::layout::FileLayout layout;
        if (pe && content == pe->content) layout = t.chain.layout(pe->id);
        StoredMesh s = t.chain.store(*inv.mesh, content, he->id, layout);
        result[p] = FileEntry{EntryKind::Mesh, he->executable, s.delta, content};
      }
    } else {
      conflicts.push_back(p + ": " + (!he ? "deleted since" : !ce ? "re-created since" : "changed since") + " " +
                          r.reverted.short_hex(7) + (he && he->kind == EntryKind::Blob ? " (not a mesh)" : ""));
      continue;
    }
    touched.push_back(p);
  }
  if (!conflicts.empty()) {
    std::string msg = "could not revert " + r.reverted.short_hex(7) + "; nothing was changed:\n";
    for (const auto& m : conflicts) msg += "\t" + m + "\n";
    msg.pop_back();
    throw Error(ErrorCode::Conflict, msg);
  }
  r.commit.parent = head;
  r.commit.branch = t.refs.head_branch_name();
  r.commit.changes = compare_trees(t.chain, now, result);
  if (r.commit.changes.empty()) {
    r.commit.nothing_to_commit = true;
    return r;
  }
  // Local changes in the way: refuse before writing anything.
  std::vector<std::string> blocked;
  for (const std::string& p : touched) {
    auto it = index.find(p);
    if (it != index.end()) {
      if (compare_work_file(repo.work_tree(), p, it->second) != WorkState::Unchanged) blocked.push_back(p);
    } else {
      FileStat st;
      bool exec;
      if (stat_file(repo.work_tree() / p, st, exec)) blocked.push_back(p);
    }
    check_no_symlink_parents(repo.work_tree(), p);
  }
  if (!blocked.empty()) {
    std::string msg = "your local changes to the following files would be overwritten by revert:\n";
    for (const auto& p : blocked) msg += "\t" + p + "\n";
    msg += "commit your changes or stash them to proceed";
    throw Error(ErrorCode::WouldOverwrite, msg);
  }
  for (const std::string& p : touched) {
    if (auto f = find_file(result, p)) {
      t.index.put(p, write_work_entry(repo, t.store, t.chain, p, *f));
    } else {
      t.index.remove(p);
      remove_work_file(repo.work_tree(), p);
    }
  }
  objects::Commit nc;
  nc.tree = write_flat_tree(t.store, result);
  nc.parents = {*head};
  nc.author = o.author;
  nc.committer = o.committer;
  std::string subject = c.message.substr(0, c.message.find('\n'));
  nc.message = "Revert \"" + subject + "\"\n\nThis reverts commit " + r.reverted.hex() + ".\n";
  r.commit.message = nc.message;
  r.commit.id = t.store.put(objects::ObjectType::Commit, objects::encode_commit(nc));
  t.refs.update_head(r.commit.id, head, "revert: " + reflog_subject(nc.message));
  t.commit();
  return r;
}

}  // namespace mvcs::vcs
