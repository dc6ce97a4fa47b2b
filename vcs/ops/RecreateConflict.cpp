#include "vcs/ops/RecreateConflict.h"

#include <algorithm>

#include "core/merge/MeshMerge.h"
#include "vcs/base/AtomicFile.h"
#include "vcs/base/Error.h"
#include "vcs/ops/ConflictedMesh.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/store/MergeState.h"
#include "vcs/worktree/WorkEntry.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
namespace {

void remove_if_present(Repository& repo, const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(std::filesystem::symlink_status(repo.work_tree() / path, ec)))
    remove_work_file(repo.work_tree(), path);
}

// Writes `u`'s files as the merge left them and returns the record, unmerged again.
UnmergedPath recreate(Repository& repo, RepoTransaction& t, UnmergedPath u) {
  for (const std::string& f : side_files(u)) remove_if_present(repo, f);
  if (u.ours) t.index.put(u.path, entry_without_stat(*u.ours));
  else t.index.remove(u.path);
  switch (u.kind) {
    case UnmergedPath::Kind::Mesh: {
      for (auto& c : u.conflicts) c.choice.reset();
      auto base = t.chain.load(u.base->id), ours = t.chain.load(u.ours->id), theirs = t.chain.load(u.theirs->id);
      core::merge::MergeResult m = core::merge::merge_meshes(*base, *ours, *theirs);
      ConflictedFiles files =
          conflicted_files(t.chain, m, u.path, u.ours->id, *ours, *theirs, std::vector<bool>(m.conflicts.size(), true));
      write_file_atomic(repo.work_tree() / u.path, files.work, u.ours->executable);
      u.conflict_files.clear();
      for (const auto& [p, bytes] : files.sides) {
        write_file_atomic(repo.work_tree() / p, bytes, false);
        u.conflict_files.push_back(p);
      }
      break;
    }
    case UnmergedPath::Kind::Content:
      write_work_entry(repo, t.store, t.chain, u.path, *u.ours);
      write_work_entry(repo, t.store, t.chain, u.theirs_file, *u.theirs);
      break;
    case UnmergedPath::Kind::DeletedByThem: write_work_entry(repo, t.store, t.chain, u.path, *u.ours); break;
    case UnmergedPath::Kind::DeletedByUs: write_work_entry(repo, t.store, t.chain, u.path, *u.theirs); break;
  }
  return u;
}

}  // namespace

void recreate_conflicts(Repository& repo, const std::vector<std::string>& paths) {
  RepoTransaction t(repo, true);
  auto state = read_merge_state(*t.txn);
  if (!state) throw Error(ErrorCode::Refused, "there is no merge in progress: --merge re-creates a merge's conflicts");
  auto record = [&](const std::string& p) -> const UnmergedPath* {
    for (const auto* list : {&state->unmerged, &state->settled})
      for (const UnmergedPath& u : *list)
        if (u.path == p) return &u;
    return nullptr;
  };
  std::vector<UnmergedPath> todo;
  for (const std::string& p : paths) {
    const UnmergedPath* u = record(p);
    if (!u) throw Error(ErrorCode::NotFound, "path '" + p + "' had no conflict in this merge");
    check_no_symlink_parents(repo.work_tree(), p);
    todo.push_back(*u);
  }
  for (UnmergedPath& u : todo) {
    const std::string path = u.path;
    UnmergedPath again = recreate(repo, t, std::move(u));
    std::erase_if(state->unmerged, [&](const UnmergedPath& x) { return x.path == path; });
    std::erase_if(state->settled, [&](const UnmergedPath& x) { return x.path == path; });
    state->unmerged.push_back(std::move(again));
  }
  std::sort(state->unmerged.begin(), state->unmerged.end(),
            [](const UnmergedPath& a, const UnmergedPath& b) { return a.path < b.path; });
  write_merge_state(*t.txn, *state);
  t.commit();
}

}  // namespace mvcs::vcs
