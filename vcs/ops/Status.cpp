#include "vcs/ops/Status.h"

#include <future>
#include <set>

#include "objects/MeshDelta.h"
#include "objects/MeshSnapshot.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/worktree/IgnoreRules.h"
#include "vcs/store/MergeState.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

namespace {

// A work file read and found to match its entry, with the stat data taken before the read.
struct Verified {
  std::string path;
  IndexEntry entry;
  FileStat seen;
};

// Re-stamps entries whose content was just verified with the stat data then seen, if the
// file still has it, it stops being racy, and nobody changed the entry meanwhile
// (compare-and-swap on the stored entry).
void refresh(Repository& repo, const std::vector<Verified>& verified) {
  if (verified.empty()) return;
  RepoTransaction t(repo, true);
  bool any = false;
  for (const auto& [path, old, seen] : verified) {
    IndexEntry e = old;
    FileStat st;
    bool exec = false;
    if (!stat_file(repo.work_tree() / path, st, exec) || st != seen) continue;
    e.stat = seen;
    e.staged_ns = now_ns();
    auto current = t.index.get(path);
    if (racy(e) || !current || encode_index_entry(*current) != encode_index_entry(old)) continue;
    t.index.put(path, e);
    any = true;
  }
  if (any) t.commit();
}

}  // namespace

namespace {

// git's "normal" untracked listing: the shallowest directory of each file that holds no
// tracked path stands for everything below it.
template <class Index>
std::vector<std::string> collapse_untracked(const std::vector<std::string>& untracked, const Index& index) {
  std::set<std::string> tracked_dirs;
  for (const auto& [path, e] : index)
    for (size_t slash = path.find('/'); slash != std::string::npos; slash = path.find('/', slash + 1))
      tracked_dirs.insert(path.substr(0, slash));
  std::vector<std::string> out;
  for (const auto& f : untracked) {
    std::string shown = f;
    for (size_t slash = f.find('/'); slash != std::string::npos; slash = f.find('/', slash + 1))
      if (!tracked_dirs.count(f.substr(0, slash))) {
        shown = f.substr(0, slash + 1);
        break;
      }
    if (out.empty() || out.back() != shown) out.push_back(shown);
  }
  return out;
}

}  // namespace

Status status(Repository& repo, Progress* progress, bool against_parent) {
  std::optional<RepoTransaction> tx(std::in_place, repo, false);
  RepoTransaction& t = *tx;
  Status s;
  s.branch = t.refs.head_branch_name();
  s.head = t.refs.resolve(kHead);
  std::optional<objects::ObjectId> base = s.head;
  if (against_parent && base) {
    auto parents = t.store.commit(*base).parents;
    base = parents.empty() ? std::nullopt : std::optional(parents[0]);
  }
  FlatTree head = read_commit_files(t.store, base);
  auto index = t.index.all();
  FlatTree staged = staged_files(index);
  s.staged = compare_trees(t.chain, head, staged);
  s.merge = read_merge_state(*t.txn);
  std::set<std::string> unmerged, side_files;
  if (s.merge)
    for (const auto& u : s.merge->unmerged) {
      unmerged.insert(u.path);
      for (std::string& f : vcs::side_files(u)) side_files.insert(std::move(f));
    }

  ProgressScope bar(progress, "Checking work tree", index.size());
  uint64_t done = 0;
  std::vector<Verified> verified;  // entries read and found unchanged
  for (const auto& [path, e] : index) {
    bar.advance(++done);
    if (unmerged.count(path)) continue;  // listed as unmerged, not as a local change
    // An entry that knows its file's bytes is compared by their hash alone; a changed mesh
    // is then parsed while its staged version loads on the other core.
    std::optional<WorkFile> loaded;
    std::string unreadable;
    WorkState w = WorkState::Modified;
    try {
      w = e.file ? compare_work_bytes(repo.work_tree(), path, e, &loaded)
                 : compare_work_file(repo.work_tree(), path, e, &loaded, false);
    } catch (const Error& err) {
      if (err.code() != ErrorCode::BadInput) throw;
      unreadable = err.what();
    }
    if (w == WorkState::Unchanged) {
      // Read and found the same (touched, or racy): re-stamped with the stat data taken
      // before the read, so the next status trusts it again.
      if (loaded) verified.push_back({path, e, loaded->stat});
      continue;
    }
    PathChange c;
    c.path = path;
    c.old_entry = file_entry(e);
    c.mesh = e.kind == objects::EntryKind::Mesh;
    if (w == WorkState::Deleted) {
      c.kind = PathChange::Kind::Deleted;
      if (c.mesh) c.faces_deleted = stored_face_count(t.store, e.id);
      s.unstaged.push_back(std::move(c));
      continue;
    }
    c.kind = PathChange::Kind::Modified;
    std::future<std::shared_ptr<const core::Mesh>> staged_mesh;
    if (unreadable.empty() && e.kind == objects::EntryKind::Mesh && is_mesh_path(path) && !(loaded && loaded->mesh))
      staged_mesh = std::async(std::launch::async, [&t, &e] { return t.chain.load(e.id); });
    const bool content_due = !(loaded && loaded->mesh);  // a format-1 comparison computed it
    try {
      if (!unreadable.empty()) throw Error(ErrorCode::BadInput, unreadable);
      if (!loaded) loaded = read_work_bytes(repo.work_tree(), path);  // did not parse above
      parse_work_mesh(*loaded, path);
    } catch (const Error& err) {
      if (staged_mesh.valid()) staged_mesh.wait();
      if (err.code() != ErrorCode::BadInput) throw;
      c.unreadable = err.what();
      s.unstaged.push_back(std::move(c));
      continue;
    }
    if (loaded->mesh) {
      c.mesh = true;
      std::future<objects::ObjectId> content;  // beside the delta, on the other core
      if (content_due)
        content = std::async(std::launch::async, [&loaded] { return objects::mesh_content_id(*loaded->mesh); });
      if (e.kind == objects::EntryKind::Mesh) {
        auto staged = staged_mesh.valid() ? staged_mesh.get() : t.chain.load(e.id);
        auto d = objects::compute_delta(staged.get(), *loaded->mesh, std::nullopt, 0);
        c.faces_added = d.faces_added;
        c.faces_deleted = d.faces_deleted;
        if (!d.faces_added && !d.faces_deleted) c.same_mesh = same_mesh_kind(*staged, *loaded->mesh);
      } else {
        c.faces_added = loaded->mesh->face_count();
      }
      if (content.valid()) loaded->content = content.get();
    }
    if (!loaded->mesh && loaded->content == objects::ObjectId{}) loaded->file = loaded->content = file_id(loaded->bytes);
    c.new_entry = FileEntry{loaded->kind, loaded->executable, loaded->content, loaded->content};
    s.unstaged.push_back(std::move(c));
  }
  std::vector<std::string> listing = list_work_files(repo.work_tree());
  IgnoreRules ignore = IgnoreRules::load(repo.work_tree(), listing);
  for (const std::string& f : listing)
    if (!index.count(f) && !ignore.ignored(f) && !unmerged.count(f) && !side_files.count(f)) s.untracked.push_back(f);
  s.untracked_collapsed = collapse_untracked(s.untracked, index);
  tx.reset();
  try {
    refresh(repo, verified);
  } catch (const StorageError&) {
    // Only an optimisation: a read-only store simply stays racy.
  }
  return s;
}

}  // namespace mvcs::vcs
