#include "vcs/history/CommitWalk.h"
#include "vcs/ops/Merge.h"

#include "core/merge/MergedFile.h"
#include "vcs/ops/ConflictedMesh.h"

#include <set>

#include "objects/MeshSnapshot.h"
#include "vcs/ops/Checkout.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/repo/Hooks.h"
#include "vcs/repo/MergeTolerance.h"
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
    if (!used_t.count(p)) x.theirs = find_file(t, p);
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
  std::optional<std::string> bytes;  // or these unstored bytes (an unmerged mesh's file)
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
  FlatTree files = staged_files(t.index.all());
  objects::Commit c;
  c.tree = write_flat_tree(t.store, files);
  c.parents = {state.orig_head, state.theirs};
  c.author = o.author;
  if (state.pick) {
    c.parents = {state.orig_head};
    c.author = t.store.commit(state.theirs).author;
  }
  c.committer = o.committer;
  c.message = o.message ? *o.message : state.message;
  if (c.message.empty()) throw Error(ErrorCode::BadInput, "aborting the merge commit due to an empty message");
  if (c.message.back() != '\n') c.message += '\n';
  r.commit = t.store.put(objects::ObjectType::Commit, objects::encode_commit(c));
  r.message = c.message;
  r.kind = MergeResult::Kind::Merged;
  r.changes = compare_trees(t.chain, read_commit_files(t.store, state.orig_head), files);
  const std::string reason = state.pick ? "cherry-pick: " + reflog_subject(c.message)
                             : o.reflog_action.empty() ? "commit (merge): " + reflog_subject(c.message)
                                                       : o.reflog_action + ": Merge made by the 'mesh' strategy.";
  t.refs.update_head(*r.commit, head, reason);
  clear_merge_state(*t.txn);
}

bool remove_if_present(Repository& repo, const std::string& path) {
  std::error_code ec;
  if (path.empty() || !std::filesystem::exists(std::filesystem::symlink_status(repo.work_tree() / path, ec))) return false;
  remove_work_file(repo.work_tree(), path);
  return true;
}

// Where HEAD is and whether there is anything to merge: fills r.branch, r.old_head and
// r.base; returns false when HEAD already contains `theirs`.
bool prepare(Repository& repo, const ObjectId& theirs, MergeResult& r) {
  RepoTransaction t(repo, false);
  refuse_during_merge(*t.txn, "merge");
  std::optional<ObjectId> head = t.refs.resolve(kHead);
  r.branch = t.refs.head_branch_name();
  r.old_head = head;
  if (head && reaches(t.store, *head, theirs)) {
    r.commit = head;
    return false;
  }
  if (head) r.base = merge_base(t.store, *head, theirs);
  if (head && !r.base)
    throw Error(ErrorCode::Refused, "refusing to merge unrelated histories: " + head->short_hex(7) + " and " +
                                        theirs.short_hex(7) + " share no commit");
  return true;
}

void fast_forward_merge(Repository& repo, const MergeOptions& o, MergeResult& r, Progress* progress) {
  FlatTree before;
  {
    RepoTransaction t(repo, false);
    before = read_commit_files(t.store, r.old_head);
  }
  SwitchResult s = fast_forward(repo, r.theirs, r.old_head, progress, o.reflog_action + ": Fast-forward");
  r.kind = MergeResult::Kind::FastForward;
  r.commit = r.theirs;
  r.files_written = s.files_written;
  r.files_removed = s.files_removed;
  {
    RepoTransaction t(repo, false);
    r.changes = compare_trees(t.chain, before, read_commit_files(t.store, r.theirs));
  }
  run_post_merge(repo, o);
}

// How one path merged: a clean result, or an unmerged path and what its work file shows.
struct PathOutcome {
  PathMerge merged;
  bool clean = true;
  Entry result;  // when clean (none: the path is deleted)
  UnmergedPath unmerged;
  std::optional<ConflictedFiles> conflicted;  // a conflicted mesh's work file and conflict files
};

// Stores the merged mesh as the file it is in ours' layout (core/merge/MergedFile.h).
FileEntry store_merged(MeshChain& chain, const core::merge::MergeResult& m, const FileEntry& ours_entry,
                       const core::Mesh& ours) {
  core::merge::MergedFile file = core::merge::merged_file(m.mesh, m.from_ours, ours, chain.layout(ours_entry.id));
  ObjectId content = objects::mesh_content_id(m.mesh);
  StoredMesh s = chain.store(m.mesh, content, ours_entry.id, file.layout);
  return FileEntry{EntryKind::Mesh, ours_entry.executable, s.delta, content};
}

// Both sides changed a mesh: region by region (core::merge), conflicts settled by
// o.favour when given.
void merge_mesh_path(MeshChain& chain, const Triple& x, const MergeOptions& o, const core::merge::MergeOptions& mo,
                     PathOutcome& out) {
  auto bm = chain.load(x.base->id);
  auto om = chain.load(x.ours->id);
  auto tm = chain.load(x.theirs->id);
  core::merge::MergeResult m = core::merge::merge_meshes(*bm, *om, *tm, mo);
  out.merged.identical_regions = m.identical_regions;
  out.merged.ours_transform = m.ours_transform;
  out.merged.theirs_transform = m.theirs_transform;
  if (m.clean() || o.favour) {
    out.merged.how = PathMerge::How::MeshMerged;
    out.merged.conflicts_favoured = m.conflicts.size();
    out.result = store_merged(chain, m, *x.ours, *om);
    return;
  }
  out.clean = false;
  out.unmerged.kind = UnmergedPath::Kind::Mesh;
  for (const auto& c : m.conflicts)
    out.unmerged.conflicts.push_back({c.number, c.base_faces, c.ours_faces, c.theirs_faces, c.box, {}});
  out.conflicted = conflicted_files(chain, m, x.path, x.ours->id, *om, *tm, std::vector<bool>(m.conflicts.size(), true));
  for (const auto& [p, bytes] : out.conflicted->sides) out.unmerged.conflict_files.push_back(p);
}

// git's three-way rule for one path, with meshes merged region by region.
PathOutcome merge_path(MeshChain& chain, const Triple& x, const MergeOptions& o, const core::merge::MergeOptions& mo) {
  PathOutcome out;
  out.merged.path = x.path;
  out.merged.renamed_from = x.renamed_from;
  out.unmerged.path = x.path;
  out.unmerged.base = x.base;
  out.unmerged.ours = x.ours;
  out.unmerged.theirs = x.theirs;
  auto deleted_on_one_side = [&] {
    out.clean = false;
    out.unmerged.kind = x.ours ? UnmergedPath::Kind::DeletedByThem : UnmergedPath::Kind::DeletedByUs;
  };
  if (x.base && x.renamed_from && (!x.ours || !x.theirs)) {
    deleted_on_one_side();  // one side renamed it, the other deleted it: git's rename/delete conflict
  } else if (same(x.ours, x.theirs) || same(x.base, x.theirs)) {
    out.result = x.ours;
  } else if (same(x.base, x.ours)) {
    out.result = x.theirs;
  } else if (x.ours && x.theirs) {
    bool meshes = x.ours->kind == EntryKind::Mesh && x.theirs->kind == EntryKind::Mesh && x.base &&
                  x.base->kind == EntryKind::Mesh;
    if (meshes) {
      merge_mesh_path(chain, x, o, mo, out);
    } else if (o.favour) {
      out.merged.how = PathMerge::How::Favoured;
      out.result = *o.favour == Side::Ours ? x.ours : x.theirs;
    } else {
      out.clean = false;
      out.unmerged.kind = UnmergedPath::Kind::Content;
      out.unmerged.theirs_file = x.path + ".theirs";
    }
  } else {
    deleted_on_one_side();
  }
  return out;
}

// What the merge writes: the index to be, the work files, and the PATH.theirs files of
// unmerged non-mesh files.
struct MergePlan {
  FlatTree result_index;
  std::map<std::string, WorkTarget> work;
  std::map<std::string, FileEntry> theirs_files;
  std::map<std::string, std::string> conflict_files;  // conflicted meshes' side files: bytes
};

// Adds one path's outcome to the plan, the result and (when unmerged) the merge state.
void plan_path(const Triple& x, PathOutcome out, const FlatTree& ours_files, MergePlan& plan, MergeState& state,
               MergeResult& r) {
  // Ours' file moves to the result path when theirs renamed it.
  if (!x.ours_path.empty() && x.ours_path != x.path) {
    plan.result_index.erase(x.ours_path);
    plan.work[x.ours_path] = WorkTarget{};
  }
  if (out.clean) {
    bool ours_here = x.ours_path.empty() || x.ours_path == x.path;
    if (ours_here && same(out.result, find_file(ours_files, x.path))) return;  // nothing changes in ours
    if (out.result) plan.result_index[x.path] = *out.result;
    else plan.result_index.erase(x.path);
    plan.work[x.path] = WorkTarget{out.result, std::nullopt};
    r.paths.push_back(out.merged);
    return;
  }
  out.merged.how = PathMerge::How::Unmerged;
  r.paths.push_back(out.merged);
  // Unmerged: the index keeps ours' version; the work file shows the merge so far.
  if (x.ours) plan.result_index[x.path] = *x.ours;
  else plan.result_index.erase(x.path);
  if (out.conflicted) {
    plan.work[x.path] = WorkTarget{std::nullopt, std::move(out.conflicted->work)};
    for (auto& [p, bytes] : out.conflicted->sides) plan.conflict_files[p] = std::move(bytes);
  }
  else if (out.unmerged.kind == UnmergedPath::Kind::DeletedByUs) plan.work[x.path] = WorkTarget{x.theirs, std::nullopt};
  else if (x.ours_path != x.path) plan.work[x.path] = WorkTarget{x.ours, std::nullopt};
  if (!out.unmerged.theirs_file.empty()) plan.theirs_files[out.unmerged.theirs_file] = *x.theirs;
  state.unmerged.push_back(std::move(out.unmerged));
}

// Refuses before anything is written, not halfway through.
void refuse_overwrites(Repository& repo, const std::map<std::string, IndexEntry>& index, const MergePlan& plan) {
  std::vector<std::string> blocked;
  auto check = [&](const std::string& p) {
    if (in_the_way(repo, index, p)) blocked.push_back(p);
    check_no_symlink_parents(repo.work_tree(), p);
  };
  for (const auto& [p, w] : plan.work) check(p);
  for (const auto& [p, e] : plan.theirs_files) check(p);
  for (const auto& [p, bytes] : plan.conflict_files) check(p);
  if (blocked.empty()) return;
  std::string msg = "your local changes or untracked files at these paths would be overwritten by merge:\n";
  for (const auto& p : blocked) msg += "\t" + p + "\n";
  msg += "commit, stash or move them before you merge; nothing was changed";
  throw Error(ErrorCode::WouldOverwrite, msg);
}

// Writes the plan's work files and brings the index to the plan's.
void write_plan(Repository& repo, RepoTransaction& t, const std::map<std::string, IndexEntry>& index,
                MergePlan& plan, MergeState& state, MergeResult& r) {
  for (auto& [p, w] : plan.work) {
    state.touched.push_back(p);
    if (w.bytes) {
      auto e = find_file(plan.result_index, p);
      write_file_atomic(repo.work_tree() / p, *w.bytes, e && e->executable);
      ++r.files_written;
    } else if (w.entry) {
      IndexEntry written = write_work_entry(repo, t.store, t.chain, p, *w.entry);
      ++r.files_written;
      if (same(find_file(plan.result_index, p), w.entry)) t.index.put(p, written);
    } else {
      if (remove_if_present(repo, p)) ++r.files_removed;
    }
  }
  for (const auto& [p, e] : plan.theirs_files) {
    write_work_entry(repo, t.store, t.chain, p, e);
    ++r.files_written;
  }
  for (const auto& [p, bytes] : plan.conflict_files) {
    write_file_atomic(repo.work_tree() / p, bytes, false);
    ++r.files_written;
  }
  // Index entries whose work file was not written (unmerged paths keep ours' entry).
  for (const auto& [p, e] : plan.result_index) {
    auto w = plan.work.find(p);
    if (w != plan.work.end() && w->second.entry && same(w->second.entry, e)) continue;
    auto cur = index.find(p);
    if (cur != index.end() && same(file_entry(cur->second), e))
      continue;
    t.index.put(p, entry_without_stat(e));
  }
  for (const auto& [p, e] : index)
    if (!plan.result_index.count(p)) t.index.remove(p);
}

// Ends a three-way merge whose files are written: stops with the merge state when paths
// are unmerged, else commits (through continue_merge() when pre-merge-commit must see the
// merge staged first).
MergeResult finish(Repository& repo, RepoTransaction& t, const MergeState& state, const MergeOptions& o,
                   MergeResult r) {
  r.unmerged = state.unmerged;
  if (!state.unmerged.empty()) {
    r.kind = MergeResult::Kind::Conflicted;
    r.message = state.message;
    write_merge_state(*t.txn, state);
    t.commit();
    return r;
  }
  if (state.pick && same_files(staged_files(t.index.all()), read_commit_files(t.store, state.orig_head))) {
    t.commit();  // HEAD has the change already: nothing to commit, as git's "empty" pick
    r.kind = MergeResult::Kind::UpToDate;
    return r;
  }
  // git runs neither merge hook for a cherry-pick.
  if (!state.pick && o.verify && hook_present(repo, "pre-merge-commit")) {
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
  if (!state.pick) run_post_merge(repo, o);
  return r;
}

}  // namespace

core::merge::MergeOptions mesh_merge_options(Repository& repo, const MergeOptions& o) {
  core::merge::MergeOptions mo;
  mo.match = o.match;
  if (o.favour) mo.conflict_default = *o.favour;
  mo.tolerance = merge_tolerance(repo.config());
  return mo;
}

MergeResult merge(Repository& repo, const std::string& rev, const MergeOptions& o, Progress* progress) {
  ObjectId theirs;
  std::string label;
  {
    RepoTransaction t(repo, false);
    theirs = resolve_commit(t.store, t.refs, rev);
    label = label_for(t.refs, rev);
  }
  MergeOptions with_action = o;
  if (with_action.reflog_action.empty()) with_action.reflog_action = "merge " + rev;
  return merge(repo, theirs, label, with_action, progress);
}

MergeResult merge(Repository& repo, const ObjectId& theirs, const std::string& label, const MergeOptions& o,
                  Progress* progress) {
  if (repo.bare()) throw Error(ErrorCode::Refused, "this operation must be run in a work tree");
  MergeResult r;
  r.theirs = theirs;
  if (!prepare(repo, theirs, r)) return r;  // already up to date
  const std::optional<ObjectId> head = r.old_head;
  if (!head || (!o.no_ff && r.base == head)) {
    fast_forward_merge(repo, o, r, progress);
    return r;
  }

  MergeState state;
  state.theirs = theirs;
  state.orig_head = *head;
  state.base = r.base;
  state.label = label;
  state.message = o.message ? *o.message : default_message(label, r.branch);
  return merge_three_way(repo, std::move(r), std::move(state), o, progress);
}

MergeResult merge_three_way(Repository& repo, MergeResult r, MergeState state, const MergeOptions& o,
                            Progress* progress) {
  require_identity(o);  // before anything is written: a three-way merge ends in a commit
  RepoTransaction t(repo, true);
  if (t.refs.resolve(kHead) != state.orig_head)
    throw Error(ErrorCode::RefConflict, "HEAD moved meanwhile; nothing was changed");
  FlatTree base_files = read_commit_files(t.store, state.base);
  FlatTree ours_files = read_commit_files(t.store, state.orig_head);
  FlatTree theirs_files = read_commit_files(t.store, state.theirs);
  auto index = t.index.all();
  if (!same_files(staged_files(t.index.all()), ours_files))
    throw Error(ErrorCode::WouldOverwrite, std::string("your index has staged changes; commit or stash them before you ") +
                                               (state.pick ? "cherry-pick" : "merge"));

  MergePlan plan;
  plan.result_index = ours_files;
  std::vector<Triple> triples = pair_files(t.chain, base_files, ours_files, theirs_files);
  const core::merge::MergeOptions mesh_options = mesh_merge_options(repo, o);
  ProgressScope bar(progress, "Merging", triples.size());
  uint64_t done = 0;
  for (const Triple& x : triples) {
    bar.advance(++done);
    plan_path(x, merge_path(t.chain, x, o, mesh_options), ours_files, plan, state, r);
  }
  refuse_overwrites(repo, index, plan);
  write_plan(repo, t, index, plan, state, r);
  return finish(repo, t, state, o, std::move(r));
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
  if (o.verify && !state.pick) {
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
  r.branch = t.refs.head_branch_name();
  commit_merge(t, state, o, r);
  t.commit();
  if (!state.pick) run_post_merge(repo, o);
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
    if (auto e = find_file(orig, p)) t.index.put(p, write_work_entry(repo, t.store, t.chain, p, *e));
    else remove_if_present(repo, p);
  }
  for (const auto& u : state->unmerged)
    for (const std::string& f : side_files(u)) remove_if_present(repo, f);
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
    for (const std::string& f : side_files(u)) remove_if_present(repo, f);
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
    mo.tolerance = merge_tolerance(repo.config());  // as the merge that recorded the conflicts
    for (const auto& c : u.conflicts) {
      mo.conflict_choices.push_back(c.choice ? *c.choice : Side::Ours);
      if (!c.choice) r.pending.push_back(c.number);
    }
    auto ours = t.chain.load(u.ours->id);
    auto theirs = t.chain.load(u.theirs->id);
    core::merge::MergeResult m = core::merge::merge_meshes(*t.chain.load(u.base->id), *ours, *theirs, mo);
    if (m.conflicts.size() != u.conflicts.size())
      throw Error(ErrorCode::Conflict, "'" + path + "': merging again found " + std::to_string(m.conflicts.size()) +
                                           " conflicts where the merge recorded " + std::to_string(u.conflicts.size()));
    r.faces = m.mesh.face_count();
    for (const std::string& f : u.conflict_files) remove_if_present(repo, f);
    u.conflict_files.clear();
    if (r.pending.empty()) {
      t.index.put(path, write_work_entry(repo, t.store, t.chain, path, store_merged(t.chain, m, *u.ours, *ours)));
      r.resolved = true;
    } else {
      std::vector<bool> pending(u.conflicts.size(), false);
      for (uint32_t n : r.pending) pending[n - 1] = true;
      ConflictedFiles files = conflicted_files(t.chain, m, path, u.ours->id, *ours, *theirs, pending);
      write_file_atomic(repo.work_tree() / path, files.work, u.ours->executable);
      for (const auto& [p, bytes] : files.sides) {
        write_file_atomic(repo.work_tree() / p, bytes, false);
        u.conflict_files.push_back(p);
      }
    }
  }
  if (r.resolved) {
    std::erase_if(state->settled, [&](const UnmergedPath& s) { return s.path == path; });
    state->settled.push_back(std::move(*it));
    state->unmerged.erase(it);
  }
  write_merge_state(*t.txn, *state);
  t.commit();
  return r;
}

}  // namespace mvcs::vcs
