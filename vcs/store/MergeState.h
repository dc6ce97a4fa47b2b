// A merge in progress: what `mvcs merge` leaves when it stops on conflicts, until
// `merge --continue` commits it or `merge --abort` undoes it.
//
// Kept in the store's State table, so it moves in the same transaction as the index and
// refs: MERGE_HEAD (the commit being merged), ORIG_HEAD (HEAD before the merge; both are
// object ids and so roots for gc and fsck) and MERGE_STATE (this record, as JSON).
// The entries a record names belong to the merge base, ORIG_HEAD and MERGE_HEAD, which
// those roots keep reachable.
#pragma once

#include <filesystem>
#include <set>
#include <optional>
#include <string>
#include <vector>

#include "core/geometry/Box.h"
#include "core/merge/MeshMerge.h"
#include "objects/ObjectId.h"
#include "vcs/store/Backend.h"
#include "vcs/store/FlatTree.h"

namespace mvcs::vcs {

// One region conflict of a mesh, as core::merge reported it, and the user's choice.
struct ConflictRecord {
  uint32_t number = 0;  // 1-based, per path
  size_t base_faces = 0, ours_faces = 0, theirs_faces = 0;
  core::geometry::Box box;
  std::optional<core::merge::Side> choice;  // set by `mvcs resolve`
};

struct UnmergedPath {
  enum class Kind {
    Mesh,           // region conflicts; the work file has every other change applied
    Content,        // both changed a blob (or both added a file) differently: whole file
    DeletedByThem,  // ours changed it, theirs deleted it
    DeletedByUs,    // theirs changed it, ours deleted it
  };
  std::string path;  // where the result goes (ours' name after a rename)
  Kind kind = Kind::Mesh;
  std::optional<FileEntry> base, ours, theirs;  // the three versions (any may be absent)
  std::vector<ConflictRecord> conflicts;        // Mesh only, by number
  std::string theirs_file;                      // "PATH.theirs" when merge wrote one
  // Mesh formats without groups: theirs' region of each conflict, written beside the
  // work file (conflict_file_path()).
  std::vector<std::string> conflict_files;
};

// The files merge writes beside an unmerged path: PATH.theirs and conflict files.
std::vector<std::string> side_files(const UnmergedPath& u);
// Where theirs' region of conflict `number` of mesh `path` goes: "dir/spot.ply" gives
// "dir/spot.conflict-1-theirs.ply" (the extension last, so tools open it).
std::string conflict_file_path(const std::string& path, uint32_t number);

struct MergeState {
  objects::ObjectId theirs;      // MERGE_HEAD
  objects::ObjectId orig_head;   // ORIG_HEAD
  std::optional<objects::ObjectId> base;
  std::string label;             // what was merged, e.g. "branch 'feature'"
  std::string message;           // the merge commit's message
  std::vector<UnmergedPath> unmerged;  // by path
  // Paths the user settled (resolve, add, rm), as the merge left them: `checkout --merge`
  // brings one back.
  std::vector<UnmergedPath> settled;
  std::vector<std::string> touched;    // paths whose work file the merge wrote or removed
  // A cherry-pick (vcs/ops/CherryPick.h) rather than a merge: its commit has ORIG_HEAD as
  // its only parent and MERGE_HEAD's author. Absent from older records: false.
  bool pick = false;
};

std::string kind_name(UnmergedPath::Kind kind);  // "mesh", "content", "deleted by them", ...

bool merge_in_progress(Transaction& txn);
// nullopt when no merge is in progress. Raises objects::CorruptObject for a damaged record.
std::optional<MergeState> read_merge_state(Transaction& txn);
void write_merge_state(Transaction& txn, const MergeState& state);
void clear_merge_state(Transaction& txn);
// Raises Error(Refused) naming `what` when a merge is in progress: operations that would
// lose it (commit, switch, stash, revert, another merge) ask the user to finish it first.
void refuse_during_merge(Transaction& txn, const std::string& what);

// The user settled `paths`: their unmerged records move to `settled`. Returns them, so
// the caller can remove the side files merge wrote for them (vcs/worktree/MergeSideFiles.h).
// Does nothing when no merge is in progress.
std::vector<UnmergedPath> drop_unmerged(Transaction& txn, const std::set<std::string>& paths);
// The side files (side_files()) of the merge in progress (none when there is none): `add`
// of a directory skips them, `status` lists them with their paths rather than as untracked.
std::set<std::string> theirs_files(Transaction& txn);

}  // namespace mvcs::vcs
