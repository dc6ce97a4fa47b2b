#include "vcs/history/CommitWalk.h"
#include "vcs/ops/Merge.h"

#include <set>

#include "objects/MeshSnapshot.h"
#include "vcs/ops/Checkout.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/repo/Hooks.h"
#include "vcs/history/MergeBase.h"
#include "vcs/history/RenameDetection.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/ops/Reset.h"
#include "vcs/repo/Revision.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkEntry.h"
#include "vcs/worktree/WorkFile.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
using core::merge::Side;
using objects::EntryKind;
using objects::ObjectId;

namespace {

using Entry = std::optional<FileEntry>;

Entry find(const FlatTree& t, const std::string& p) {
  auto it = t.find(p);
  return it == t.end() ? std::nullopt : std::optional(it->second);
}

// Versions are the same when their content and mode are: two deltas of one mesh made
// against different bases are one version.
bool same(const Entry& a, const Entry& b) {
  if (!a || !b) return !a && !b;
  return a->kind == b->kind && a->content == b->content && a->executable == b->executable;
}

// Base path -> the side's path for files the side renamed (rename_source's rule). A rename
// onto a path the other side also has is not followed: that is an add/add at that path.
std::map<std::string, std::string> renames(MeshChain& chain, const FlatTree& base, const FlatTree& side,
                                           const FlatTree& other) {
  std::map<std::string, std::string> out;
  std::set<std::string> used;
  for (const auto& [p, e] : side) {
    if (base.count(p) || other.count(p)) continue;
    auto src = rename_source(chain, base, side, p);
    if (src && used.insert(*src).second) out[*src] = p;
  }
  return out;
}

// One file followed through both sides.
struct Triple {
  std::string path;  // where the result goes
  std::optional<std::string> renamed_from;
  Entry base, ours, theirs;
  std::string ours_path;  // where ours has it ("" if absent)
};

std::vector<Triple> pair_files(MeshChain& chain, const FlatTree& b, const FlatTree& o, const FlatTree& t) {
  auto ren_o = renames(chain, b, o, t), ren_t = renames(chain, b, t, o);
  std::set<std::string> used_o, used_t;
  std::vector<Triple> out;
  for (const auto& [p, be] : b) {
    std::string op = o.count(p) ? p : ren_o.count(p) ? ren_o[p] : "";
    std::string tp = t.count(p) ? p : ren_t.count(p) ? ren_t[p] : "";
    Triple x;
    x.base = be;
    x.ours_path = op;
    if (!op.empty()) x.ours = o.at(op), used_o.insert(op);
    if (!tp.empty()) x.theirs = t.at(tp), used_t.insert(tp);
    x.path = !op.empty() && op != p ? op : !tp.empty() && tp != p ? tp : p;
    if (x.path != p) x.renamed_from = p;
    out.push_back(std::move(x));
  }
  for (const auto& [p, oe] : o) {
    if (used_o.count(p)) continue;
    Triple x;
    x.path = x.ours_path = p;
    x.ours = oe;
    if (!used_t.count(p)) x.theirs = find(t, p);
    if (x.theirs) used_t.insert(p);
    out.push_back(std::move(x));
  }
  for (const auto& [p, te] : t) {
    if (used_t.count(p)) continue;
    Triple x;
    x.path = p;
    x.theirs = te;
    out.push_back(std::move(x));
  }
  return out;
}

// What one path's work file must become.
struct WorkTarget {
  Entry entry;                     // a stored version (or none: remove the file)
  std::optional<core::Mesh> mesh;  // or this unstored mesh (an unmerged mesh's file)
};

bool same_files(const FlatTree& a, const FlatTree& b) {
  if (a.size() != b.size()) return false;
  for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j)
    if (i->first != j->first || !same(i->second, j->second)) return false;
  return true;
}

std::string label_for(const Refs& refs, const std::string& rev) {
  if (refs.raw(std::string(kBranchPrefix) + rev)) return "branch '" + rev + "'";
  if (refs.raw(std::string(kTagPrefix) + rev)) return "tag '" + rev + "'";
  if (refs.raw(std::string(kRemotePrefix) + rev)) return "remote-tracking branch '" + rev + "'";
  return "commit '" + rev + "'";
}

std::string default_message(const std::string& label, const std::optional<std::string>& branch) {
  std::string m = "Merge " + label;
  if (branch && *branch != "main" && *branch != "master") m += " into " + *branch;
  return m + "\n";
}

FlatTree index_files(const Index& index) {
  FlatTree files;
  for (const auto& [p, e] : index.all()) files[p] = FileEntry{e.kind, e.executable, e.id, e.content};
  return files;
}

// Whether the work tree has something at `path` the merge would lose: a tracked file with
// local changes, or an untracked file.
bool in_the_way(Repository& repo, const std::map<std::string, IndexEntry>& index, const std::string& path) {
  auto it = index.find(path);
  if (it != index.end()) return compare_work_file(repo.work_tree(), path, it->second) != WorkState::Unchanged;
  FileStat st;
  bool exec;
  return stat_file(repo.work_tree() / path, st, exec);
}

void run_post_merge(Repository& repo, const MergeOptions& o) {
  HookRun run;
  run.args = {"0"};
  run.env = o.hook_env;
  run_hook(repo, "post-merge", run);
}

void require_identity(const MergeOptions& o) {
  if (o.author.name.empty() || o.committer.name.empty())
    throw Error(ErrorCode::BadInput, "author identity unknown: a merge commit needs user.name and user.email\n\n"
                                     "  mvcs config --global user.name \"Your Name\"\n"
                                     "  mvcs config --global user.email \"you@example.com\"");
}

// Commits the index as the merge of `state` inside `t` and clears the state.
void commit_merge(RepoTransaction& t, const MergeState& state, const MergeOptions& o, MergeResult& r) {
  std::optional<ObjectId> head = t.refs.resolve(kHead);
  if (head != state.orig_head) throw Error(ErrorCode::RefConflict, "HEAD moved during the merge; nothing was committed");
  require_identity(o);
  FlatTree files = index_files(t.index);
  objects::Commit c;
  c.tree = write_flat_tree(t.store, files);
  c.parents = {state.orig_head, state.theirs};
  c.author = o.author;
  c.committer = o.committer;
  c.message = o.message ? *o.message : state.message;
  if (c.message.empty()) throw Error(ErrorCode::BadInput, "aborting the merge commit due to an empty message");
  if (c.message.back() != '\n') c.message += '\n';
  r.commit = t.store.put(objects::ObjectType::Commit, objects::encode_commit(c));
  r.message = c.message;
  r.kind = MergeResult::Kind::Merged;
  r.changes = compare_trees(t.chain, read_commit_files(t.store, state.orig_head), files);
  t.refs.update_head(*r.commit, head);
  clear_merge_state(*t.txn);
}

bool remove_if_present(Repository& repo, const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(std::filesystem::symlink_status(repo.work_tree() / path, ec))) return false;
  remove_work_file(repo.work_tree(), path);
  return true;
}

}  // namespace

MergeResult merge(Repository& repo, const std::string& rev, const MergeOptions& o, Progress* progress) {
  ObjectId theirs;
  std::string label;
  {
    RepoTransaction t(repo, false);
    theirs = resolve_commit(t.store, t.refs, rev);
    label = label_for(t.refs, rev);
  }
  return merge(repo, theirs, label, o, progress);
}

MergeResult merge(Repository& repo, const ObjectId& theirs, const std::string& label, const MergeOptions& o,
                  Progress* progress) {
  if (repo.bare()) throw Error(ErrorCode::Refused, "this operation must be run in a work tree");
  MergeResult r;
  r.theirs = theirs;
  std::optional<ObjectId> head;
  {
    RepoTransaction t(repo, false);
    refuse_during_merge(*t.txn, "merge");
    head = t.refs.resolve(kHead);
    if (auto b = t.refs.head_branch()) r.branch = b->substr(kBranchPrefix.size());
    r.old_head = head;
    if (head && reaches(t.store, *head, theirs)) {
      r.commit = head;
      return r;  // already up to date
    }
    if (head) r.base = merge_base(t.store, *head, theirs);
    if (head && !r.base)
      throw Error(ErrorCode::Refused, "refusing to merge unrelated histories: " + head->short_hex(7) + " and " +
                                          theirs.short_hex(7) + " share no commit");
  }
  if (!head || (!o.no_ff && r.base == head)) {
    FlatTree before;
    {
      RepoTransaction t(repo, false);
      before = read_commit_files(t.store, head);
    }
    SwitchResult s = fast_forward(repo, theirs, head, progress);
    r.kind = MergeResult::Kind::FastForward;
    r.commit = theirs;
    r.files_written = s.files_written;
    r.files_removed = s.files_removed;
    RepoTransaction t(repo, false);
    r.changes = compare_trees(t.chain, before, read_commit_files(t.store, theirs));
    run_post_merge(repo, o);
    return r;
  }

  require_identity(o);  // before anything is written: a three-way merge ends in a commit
  RepoTransaction t(repo, true);
  if (t.refs.resolve(kHead) != head) throw Error(ErrorCode::RefConflict, "HEAD moved meanwhile; nothing was changed");
  FlatTree base_files = read_commit_files(t.store, r.base);
  FlatTree ours_files = read_commit_files(t.store, head);
  FlatTree theirs_files = read_commit_files(t.store, theirs);
  auto index = t.index.all();
  if (!same_files(index_files(t.index), ours_files))
    throw Error(ErrorCode::WouldOverwrite, "your index has staged changes; commit or stash them before you merge");

  MergeState state;
  state.theirs = theirs;
  state.orig_head = *head;
  state.base = r.base;
  state.label = label;
  state.message = o.message ? *o.message : default_message(label, r.branch);

  FlatTree result_index = ours_files;  // what the index becomes
  std::map<std::string, WorkTarget> work;  // work files to write or remove
  std::map<std::string, FileEntry> theirs_blob_entry;  // PATH.theirs files to write

  std::vector<Triple> triples = pair_files(t.chain, base_files, ours_files, theirs_files);
  ProgressScope bar(progress, "Merging", triples.size());
  uint64_t done = 0;
  for (Triple& x : triples) {
    bar.advance(++done);
    PathMerge pm;
    pm.path = x.path;
    pm.renamed_from = x.renamed_from;
    Entry result;                // the clean outcome
    bool clean = true;
    UnmergedPath u;
    u.path = x.path;
    u.base = x.base;
    u.ours = x.ours;
    u.theirs = x.theirs;
    std::optional<core::Mesh> unmerged_mesh;

    if (x.base && x.renamed_from && (!x.ours || !x.theirs)) {
      // One side renamed it, the other deleted it: git's rename/delete conflict.
      clean = false;
      u.kind = x.ours ? UnmergedPath::Kind::DeletedByThem : UnmergedPath::Kind::DeletedByUs;
    } else if (same(x.ours, x.theirs) || same(x.base, x.theirs)) {
      result = x.ours;
    } else if (same(x.base, x.ours)) {
      result = x.theirs;
    } else if (x.ours && x.theirs) {
      bool meshes = x.ours->kind == EntryKind::Mesh && x.theirs->kind == EntryKind::Mesh && x.base &&
                    x.base->kind == EntryKind::Mesh;
      if (meshes) {
        core::merge::MergeOptions mo;
        mo.match = o.match;
        if (o.favour) mo.conflict_default = *o.favour;
        auto bm = t.chain.load(x.base->id);
        auto om = t.chain.load(x.ours->id);
        auto tm = t.chain.load(x.theirs->id);
        core::merge::MergeResult m = core::merge::merge_meshes(*bm, *om, *tm, mo);
        pm.identical_regions = m.identical_regions;
        if (m.clean() || o.favour) {
          pm.how = PathMerge::How::MeshMerged;
          pm.conflicts_favoured = m.conflicts.size();
          ObjectId content = objects::mesh_content_id(m.mesh);
          StoredMesh s = t.chain.store(m.mesh, content, x.ours->id);
          result = FileEntry{EntryKind::Mesh, x.ours->executable, s.delta, content};
        } else {
          clean = false;
          u.kind = UnmergedPath::Kind::Mesh;
          for (const auto& c : m.conflicts)
            u.conflicts.push_back({c.number, c.base_faces, c.ours_faces, c.theirs_faces, c.box, {}});
          unmerged_mesh = std::move(m.mesh);
        }
      } else if (o.favour) {
        pm.how = PathMerge::How::Favoured;
        result = *o.favour == Side::Ours ? x.ours : x.theirs;
      } else {
        clean = false;
        u.kind = UnmergedPath::Kind::Content;
        u.theirs_file = x.path + ".theirs";
      }
    } else {
      clean = false;
      u.kind = x.ours ? UnmergedPath::Kind::DeletedByThem : UnmergedPath::Kind::DeletedByUs;
    }

    // Ours' file moves to the result path when theirs renamed it.
    if (!x.ours_path.empty() && x.ours_path != x.path) {
      result_index.erase(x.ours_path);
      work[x.ours_path] = WorkTarget{};
    }
    if (clean) {
      bool ours_here = x.ours_path.empty() || x.ours_path == x.path;
      if (ours_here && same(result, find(ours_files, x.path))) continue;  // nothing changes in ours
      if (result) result_index[x.path] = *result;
      else result_index.erase(x.path);
      work[x.path] = WorkTarget{result, std::nullopt};
      r.paths.push_back(pm);
      continue;
    }
    pm.how = PathMerge::How::Unmerged;
    r.paths.push_back(pm);
    // Unmerged: the index keeps ours' version; the work file shows the merge so far.
    if (x.ours) result_index[x.path] = *x.ours;
    else result_index.erase(x.path);
    if (unmerged_mesh) work[x.path] = WorkTarget{std::nullopt, std::move(unmerged_mesh)};
    else if (u.kind == UnmergedPath::Kind::DeletedByUs) work[x.path] = WorkTarget{x.theirs, std::nullopt};
    else if (x.ours_path != x.path) work[x.path] = WorkTarget{x.ours, std::nullopt};
    if (!u.theirs_file.empty()) theirs_blob_entry[u.theirs_file] = *x.theirs;
    state.unmerged.push_back(std::move(u));
  }

  // Refuse before anything is written, not halfway through.
  std::vector<std::string> blocked;
  for (const auto& [p, w] : work) {
    if (in_the_way(repo, index, p)) blocked.push_back(p);
    check_no_symlink_parents(repo.work_tree(), p);
  }
  for (const auto& [p, e] : theirs_blob_entry) {
    if (in_the_way(repo, index, p)) blocked.push_back(p);
    check_no_symlink_parents(repo.work_tree(), p);
  }
  if (!blocked.empty()) {
    std::string msg = "your local changes or untracked files at these paths would be overwritten by merge:\n";
    for (const auto& p : blocked) msg += "\t" + p + "\n";
    msg += "commit, stash or move them before you merge; nothing was changed";
    throw Error(ErrorCode::WouldOverwrite, msg);
  }

  for (auto& [p, w] : work) {
    state.touched.push_back(p);
    if (w.mesh) {
      auto e = find(result_index, p);
      write_file_atomic(repo.work_tree() / p, mesh_file_bytes(*w.mesh), e && e->executable);
      ++r.files_written;
    } else if (w.entry) {
      IndexEntry written = write_work_entry(repo, t.store, t.chain, p, *w.entry);
      ++r.files_written;
      if (same(find(result_index, p), w.entry)) t.index.put(p, written);
    } else {
      if (remove_if_present(repo, p)) ++r.files_removed;
    }
  }
  for (const auto& [p, e] : theirs_blob_entry) {
    write_work_entry(repo, t.store, t.chain, p, e);
    ++r.files_written;
  }
  // Index entries whose work file was not written (unmerged paths keep ours' entry).
  for (const auto& [p, e] : result_index) {
    auto w = work.find(p);
    if (w != work.end() && w->second.entry && same(w->second.entry, e)) continue;
    auto cur = index.find(p);
    if (cur != index.end() && same(FileEntry{cur->second.kind, cur->second.executable, cur->second.id, cur->second.content}, e))
      continue;
    t.index.put(p, entry_without_stat(e));
  }
  for (const auto& [p, e] : index)
    if (!result_index.count(p)) t.index.remove(p);

  r.unmerged = state.unmerged;
  if (!state.unmerged.empty()) {
    r.kind = MergeResult::Kind::Conflicted;
    r.message = state.message;
    write_merge_state(*t.txn, state);
    t.commit();
    return r;
  }
  if (o.verify && hook_present(repo, "pre-merge-commit")) {
    // The hook must see the merge staged, as pre-commit sees a commit: stage it first.
    write_merge_state(*t.txn, state);
    t.commit();
    MergeResult c;
    try {
      c = continue_merge(repo, o);
    } catch (const Error& e) {
      if (e.code() != ErrorCode::HookFailed) throw;
      r.kind = MergeResult::Kind::HookRefused;
      r.message = state.message;
      return r;
    }
    c.paths = std::move(r.paths);
    c.base = r.base;
    c.files_written = r.files_written;
    c.files_removed = r.files_removed;
    return c;
  }
  commit_merge(t, state, o, r);
  t.commit();
  run_post_merge(repo, o);
  return r;
}

MergeResult continue_merge(Repository& repo, const MergeOptions& o) {
  MergeState state;
  {
    RepoTransaction t(repo, false);
    auto s = read_merge_state(*t.txn);
    if (!s) throw Error(ErrorCode::Refused, "there is no merge in progress (MERGE_HEAD missing)");
    state = std::move(*s);
  }
  if (!state.unmerged.empty()) {
    std::string msg = "committing is not possible because you have unmerged paths:\n";
    for (const auto& u : state.unmerged) msg += "\t" + u.path + " (" + kind_name(u.kind) + ")\n";
    msg += "hint: settle them with 'mvcs resolve PATH --ours|--theirs|--conflict N=SIDE', or edit and 'mvcs add PATH'";
    throw Error(ErrorCode::Conflict, msg);
  }
  if (o.verify) {
    HookRun run;
    run.env = o.hook_env;
    auto status = run_hook(repo, "pre-merge-commit", run);
    if (status && *status != 0)
      throw Error(ErrorCode::HookFailed, "pre-merge-commit hook exited with " + std::to_string(*status) +
                                             "; the merge is still in progress ('mvcs merge --continue' "
                                             "commits it, 'mvcs merge --abort' undoes it)");
  }
  RepoTransaction t(repo, true);
  MergeResult r;
  r.theirs = state.theirs;
  r.old_head = state.orig_head;
  r.base = state.base;
  if (auto b = t.refs.head_branch()) r.branch = b->substr(kBranchPrefix.size());
  commit_merge(t, state, o, r);
  t.commit();
  run_post_merge(repo, o);
  return r;
}

void abort_merge(Repository& repo) {
  RepoTransaction t(repo, true);
  auto state = read_merge_state(*t.txn);
  if (!state) throw Error(ErrorCode::Refused, "there is no merge to abort (MERGE_HEAD missing)");
  if (t.refs.resolve(kHead) != state->orig_head)
    throw Error(ErrorCode::Refused, "HEAD is no longer where the merge started; use 'mvcs reset --hard' instead");
  FlatTree orig = read_commit_files(t.store, state->orig_head);
  ResetResult counts;
  reset_index_and_work(repo, t, orig, false, counts);
  for (const auto& p : state->touched) check_no_symlink_parents(repo.work_tree(), p);
  for (const auto& p : state->touched) {
    if (auto e = find(orig, p)) t.index.put(p, write_work_entry(repo, t.store, t.chain, p, *e));
    else remove_if_present(repo, p);
  }
  for (const auto& u : state->unmerged) remove_if_present(repo, u.theirs_file);
  clear_merge_state(*t.txn);
  t.commit();
}

ResolveResult resolve(Repository& repo, const std::string& path, const ResolveChoice& choice) {
  RepoTransaction t(repo, true);
  auto state = read_merge_state(*t.txn);
  if (!state) throw Error(ErrorCode::Refused, "there is no merge in progress");
  auto it = std::find_if(state->unmerged.begin(), state->unmerged.end(), [&](const UnmergedPath& u) { return u.path == path; });
  if (it == state->unmerged.end()) throw Error(ErrorCode::NotFound, "'" + path + "' has no unmerged changes");
  UnmergedPath& u = *it;
  check_no_symlink_parents(repo.work_tree(), path);
  ResolveResult r;
  if (u.kind != UnmergedPath::Kind::Mesh) {
    if (!choice.regions.empty() || !choice.all)
      throw Error(ErrorCode::BadInput, "'" + path + "' is a whole-file conflict (" + kind_name(u.kind) +
                                           "); choose --ours or --theirs");
    Entry side = *choice.all == Side::Ours ? u.ours : u.theirs;
    if (side) {
      t.index.put(path, write_work_entry(repo, t.store, t.chain, path, *side));
      if (side->kind == EntryKind::Mesh) r.faces = stored_face_count(t.store, side->id);
    } else {
      t.index.remove(path);
      remove_if_present(repo, path);
    }
    remove_if_present(repo, u.theirs_file);
    r.resolved = true;
  } else {
    for (auto& c : u.conflicts)
      if (choice.all) c.choice = *choice.all;
    for (const auto& [n, side] : choice.regions) {
      if (n == 0 || n > u.conflicts.size())
        throw Error(ErrorCode::BadInput, "'" + path + "' has conflicts 1 to " + std::to_string(u.conflicts.size()) +
                                             ", not " + std::to_string(n));
      u.conflicts[n - 1].choice = side;
    }
    core::merge::MergeOptions mo;
    for (const auto& c : u.conflicts) {
      mo.conflict_choices.push_back(c.choice ? *c.choice : Side::Ours);
      if (!c.choice) r.pending.push_back(c.number);
    }
    core::merge::MergeResult m =
        core::merge::merge_meshes(*t.chain.load(u.base->id), *t.chain.load(u.ours->id), *t.chain.load(u.theirs->id), mo);
    if (m.conflicts.size() != u.conflicts.size())
      throw Error(ErrorCode::Conflict, "'" + path + "': merging again found " + std::to_string(m.conflicts.size()) +
                                           " conflicts where the merge recorded " + std::to_string(u.conflicts.size()));
    r.faces = m.mesh.face_count();
    if (r.pending.empty()) {
      ObjectId content = objects::mesh_content_id(m.mesh);
      StoredMesh s = t.chain.store(m.mesh, content, u.ours->id);
      t.index.put(path, write_work_entry(repo, t.store, t.chain, path,
                                         FileEntry{EntryKind::Mesh, u.ours->executable, s.delta, content}));
      r.resolved = true;
    } else {
      write_file_atomic(repo.work_tree() / path, mesh_file_bytes(m.mesh), u.ours->executable);
    }
  }
  if (r.resolved) state->unmerged.erase(it);
  write_merge_state(*t.txn, *state);
  t.commit();
  return r;
}

}  // namespace mvcs::vcs
