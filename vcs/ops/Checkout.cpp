#include "vcs/ops/Checkout.h"

#include <set>

#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/worktree/PathSpec.h"
#include "vcs/store/MergeState.h"
#include "vcs/store/SameFile.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkEntry.h"
#include "vcs/worktree/WorkFile.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
using objects::EntryKind;
using objects::ObjectId;

namespace {

std::optional<FileEntry> as_file(const std::optional<IndexEntry>& e) {
  if (!e) return std::nullopt;
  return file_entry(*e);
}

IndexEntry write_entry(Repository& repo, RepoTransaction& t, const std::string& path, const FileEntry& f) {
  return write_work_entry(repo, t.store, t.chain, path, f);
}

// Whether the work tree already holds `b` at `p` (a switch killed halfway wrote it).
bool holds(const std::optional<WorkFile>& loaded, const std::optional<FileEntry>& b) {
  return loaded && b && loaded->kind == b->kind && loaded->content == b->content;
}

// Whether local changes keep the switch from writing or removing `p` (from `a` to `b`):
// staged changes, changed or untracked files, unless a file already holds exactly the
// target's content (a re-run of a switch that was interrupted finishes it).
bool in_the_way(Repository& repo, const std::map<std::string, IndexEntry>& index, const std::string& p,
                const std::optional<FileEntry>& a, const std::optional<FileEntry>& b) {
  auto it = index.find(p);
  std::optional<IndexEntry> idx = it == index.end() ? std::nullopt : std::optional(it->second);
  if (as_file(idx) != a) return true;
  std::optional<WorkFile> loaded;
  if (idx) {
    WorkState w = compare_work_file(repo.work_tree(), p, *idx, &loaded);
    if (w == WorkState::Unchanged || (w == WorkState::Deleted && !b)) return false;
    if (w == WorkState::Deleted) return true;
  } else {
    FileStat st;
    bool exec;
    if (!stat_file(repo.work_tree() / p, st, exec)) return false;
  }
  if (!b) return true;
  try {
    if (!loaded) loaded = read_work_file(repo.work_tree(), p);
  } catch (const Error&) {
    return true;  // not even a mesh: certainly not the target's
  }
  return !holds(loaded, b);
}

// File/directory conflicts, found before anything is written: where the target has a
// file, a directory in the work tree must hold only files the switch removes; where it
// has a directory, a file on the way must be one the switch removes.
void find_shape_conflicts(Repository& repo, const FlatTree& to, const std::set<std::string>& removed,
                          std::vector<std::string>& blocked) {
  namespace fs = std::filesystem;
  std::error_code ec;
  std::set<std::string> seen;
  for (const auto& [p, f] : to) {
    for (size_t slash = p.find('/'); slash != std::string::npos; slash = p.find('/', slash + 1)) {
      std::string dir = p.substr(0, slash);
      if (!seen.insert(dir).second) continue;
      auto st = fs::symlink_status(repo.work_tree() / dir, ec);
      if (fs::exists(st) && !fs::is_directory(st) && !removed.count(dir))
        blocked.push_back(dir + " (a file where the target has a directory)");
    }
    if (!fs::is_directory(fs::symlink_status(repo.work_tree() / p, ec))) continue;
    for (const std::string& inside : list_work_files(repo.work_tree(), p))
      if (!removed.count(inside)) {
        blocked.push_back(p + " (a directory where the target has a file)");
        break;
      }
  }
}

// Moves the work tree and index from commit `head` to `r.commit` inside `t`, refusing
// (before writing anything) where local changes or a file/directory clash are in the way.
void move_work_tree(Repository& repo, RepoTransaction& t, const std::optional<ObjectId>& head, SwitchResult& r,
                    Progress* progress) {
  FlatTree from = read_commit_files(t.store, head);
  FlatTree to = read_commit_files(t.store, r.commit);
  auto index = t.index.all();
  std::set<std::string> paths;
  for (const auto& [p, e] : from) paths.insert(p);
  for (const auto& [p, e] : to) paths.insert(p);

  std::vector<std::string> blocked, writes;
  std::set<std::string> removed;
  for (const std::string& p : paths) {
    auto a = find_file(from, p), b = find_file(to, p);
    if (a == b) continue;
    if (in_the_way(repo, index, p, a, b)) blocked.push_back(p);
    else if (b) writes.push_back(p);
    else removed.insert(p);
  }
  find_shape_conflicts(repo, to, removed, blocked);
  if (!blocked.empty()) {
    std::string msg = "your local changes to the following files would be overwritten by checkout:\n";
    for (const auto& p : blocked) msg += "\t" + p + "\n";
    msg += "commit your changes or stash them before you switch branches";
    throw Error(ErrorCode::WouldOverwrite, msg);
  }

  // Refuse before anything is written, not halfway through.
  for (const std::string& p : removed) check_no_symlink_parents(repo.work_tree(), p);
  for (const std::string& p : writes) check_no_symlink_parents(repo.work_tree(), p);
  remove_stale_temporaries(repo.work_tree(), writes);
  ProgressScope bar(progress, "Checking out", removed.size() + writes.size());
  uint64_t done = 0;
  // Removals first: a directory the target has as a file empties before the file comes.
  for (const std::string& p : removed) {
    bar.advance(++done);
    t.index.remove(p);
    remove_work_file(repo.work_tree(), p);
    ++r.files_removed;
  }
  for (const std::string& p : writes) {
    bar.advance(++done);
    t.index.put(p, write_entry(repo, t, p, *find_file(to, p)));
    ++r.files_written;
  }
}

}  // namespace

SwitchResult switch_to(Repository& repo, const std::string& name, bool detach, bool create,
                       const std::optional<std::string>& start, Progress* progress, const std::string& reason) {
  RepoTransaction t(repo, true);
  refuse_during_merge(*t.txn, "switch branches");
  SwitchResult r;
  std::optional<ObjectId> head = t.refs.resolve(kHead);
  r.previous = head;
  std::string ref = std::string(kBranchPrefix) + name;
  if (create) {
    if (!valid_ref_name(name)) throw Error(ErrorCode::BadRevision, "'" + name + "' is not a valid branch name");
    if (t.refs.raw(ref)) throw Error(ErrorCode::AlreadyExists, "a branch named '" + name + "' already exists");
    r.commit = resolve_commit(t.store, t.refs, start.value_or("HEAD"));
    t.refs.update(ref, r.commit, std::nullopt, reason.empty() ? "branch: Created from " + start.value_or("HEAD") : reason);
    r.created = true;
  } else if (detach) {
    r.commit = resolve_commit(t.store, t.refs, name);
  } else {
    auto id = t.refs.resolve(ref);
    if (!id) {
      if (t.refs.raw(ref) == std::nullopt && t.refs.head_branch() == ref)
        throw Error(ErrorCode::NotFound, "branch '" + name + "' has no commits yet");
      throw Error(ErrorCode::NotFound, "invalid reference: " + name);
    }
    r.commit = *id;
  }
  if (!detach) r.branch = name;
  move_work_tree(repo, t, head, r, progress);
  const std::string from = t.refs.head_branch_name().value_or(head ? head->hex() : std::string("(unborn)"));
  const std::string moving = reason.empty() ? "checkout: moving from " + from + " to " + name : reason;
  if (detach) t.refs.set_detached(kHead, r.commit, moving);
  else t.refs.set_symbolic(kHead, ref, moving);
  t.commit();
  return r;
}

std::vector<std::string> restore(Repository& repo, const std::vector<std::string>& specs, const RestoreOptions& o,
                                 Progress* progress) {
  RepoTransaction t(repo, true);
  auto index = t.index.all();
  FlatTree staged = staged_files(index);
  // The source: a named revision, else HEAD for the index and the index for the work tree.
  FlatTree source;
  if (o.source) source = read_commit_files(t.store, resolve_commit(t.store, t.refs, *o.source));
  else if (o.staged) source = read_commit_files(t.store, t.refs.resolve(kHead));
  else source = staged;

  std::set<std::string> paths;
  for (const std::string& spec : specs) {
    bool matched = false;
    for (const auto& [p, e] : source)
      if (path_matches(p, spec)) { paths.insert(p); matched = true; }
    // Paths absent from the source are removed from what is restored.
    for (const auto& [p, e] : staged)
      if (path_matches(p, spec) && (o.staged || o.source)) { paths.insert(p); matched = true; }
    if (!matched) throw Error(ErrorCode::NotFound, "pathspec '" + spec + "' did not match any file(s) known to mvcs");
  }
  if (o.worktree)
    for (const std::string& p : paths) check_no_symlink_parents(repo.work_tree(), p);
  ProgressScope bar(progress, "Restoring", paths.size());
  uint64_t done = 0;
  std::vector<std::string> out;
  for (const std::string& p : paths) {
    bar.advance(++done);
    auto src = find_file(source, p);
    if (o.worktree) {
      if (src) {
        IndexEntry e = write_entry(repo, t, p, *src);
        // Without --staged the index keeps its content, and takes the fresh stat data only
        // where the file now holds that very content.
        auto it = index.find(p);
        if (o.staged || (it != index.end() && it->second.id == e.id)) t.index.put(p, e);
      } else {
        remove_work_file(repo.work_tree(), p);
        if (o.staged) t.index.remove(p);
      }
    } else if (o.staged) {
      if (!src) {
        t.index.remove(p);
      } else {
        IndexEntry e;
        auto it = index.find(p);
        e.kind = src->kind;
        e.executable = src->executable;
        e.id = src->id;
        e.content = src->content;
        // Keep the old stat data only if it described this very content.
        if (it != index.end() && same_file(t.chain, it->second, *src)) {
          e.file = it->second.file;
          e.stat = it->second.stat;
          e.staged_ns = it->second.staged_ns;
        }
        t.index.put(p, e);
      }
    }
    out.push_back(p);
  }
  t.commit();
  return out;
}

SwitchResult fast_forward(Repository& repo, const ObjectId& target, const std::optional<ObjectId>& expected_head,
                          Progress* progress, const std::string& reason) {
  RepoTransaction t(repo, true);
  SwitchResult r;
  std::optional<ObjectId> head = t.refs.resolve(kHead);
  if (head != expected_head) throw Error(ErrorCode::RefConflict, "HEAD moved meanwhile; nothing was changed");
  r.commit = target;
  r.branch = t.refs.head_branch_name();
  move_work_tree(repo, t, head, r, progress);
  t.refs.update_head(target, head, reason);
  t.commit();
  return r;
}

}  // namespace mvcs::vcs
