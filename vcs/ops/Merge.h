// `mvcs merge`: join another line of history into HEAD's, path by path, meshes by regions.
//
// merge() first looks at ancestry: REV already in HEAD is "up to date"; HEAD in REV
// fast-forwards (vcs/ops/Checkout.h, fast_forward) unless `no_ff`. Otherwise it merges each
// path three-way against the merge base (vcs/history/MergeBase.h):
//  - Renames are found on each side against the base with the rule of `log --follow`
//    (vcs/history/RenameDetection.h); a file renamed on one side and changed on the other is
//    merged under its new name. When both sides renamed it differently, ours' name wins.
//  - A path one side changed (or added, or deleted) and the other left alone takes that
//    side's version; both making the same change is no conflict. Versions compare by
//    content id and mode, never by delta id.
//  - Both changed a mesh: core::merge::merge_meshes. Region conflicts leave the path
//    unmerged, its work file holding every other change with each conflict from ours.
//  - Both changed a blob differently, or added different files at one path: the work tree
//    keeps ours and theirs is written beside it as PATH.theirs.
//  - One changed (or renamed) it, the other deleted it: the changed version stays in the
//    work tree.
//  With `favour` (-X ours|theirs), mesh and content conflicts take that side and do not
//  stop the merge; changed/deleted conflicts still do, as in git.
// A clean merge commits "Merge branch 'REV'" (or the given message) with parents HEAD and
// REV. A merge with unmerged paths writes the merge state (vcs/store/MergeState.h) and stops
// (Kind::Conflicted); `resolve`, `add` and `rm` settle paths, continue_merge() commits,
// abort_merge() restores the state before the merge.
//
// Like git it refuses (Error(WouldOverwrite)) to start when the index differs from HEAD,
// when a path it must write has local changes, or when an untracked file is in the way
// (PATH.theirs included); nothing changes then. Everything the merge writes to the store,
// the index and the refs is one transaction; work files are written before it commits.
// Hooks: pre-merge-commit (non-zero: the merge stays in progress, fully staged, and the
// result is Kind::HookRefused) and post-merge, as vcs/repo/Hooks.h describes.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/matching/MeshMatching.h"
#include "core/merge/MeshMerge.h"
#include "objects/ObjectId.h"
#include "objects/Signature.h"
#include "vcs/store/MergeState.h"
#include "vcs/history/PathChange.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct MergeOptions {
  std::optional<std::string> message;  // default: git's "Merge branch 'REV'"
  bool no_ff = false;
  std::optional<core::merge::Side> favour;  // -X ours|theirs
  objects::Signature author, committer;  // empty names: Error(BadInput) if a commit is due
  bool verify = true;  // run pre-merge-commit (post-merge always runs)
  std::vector<std::pair<std::string, std::string>> hook_env;
  core::matching::MatchOptions match;
  // What the reflog calls this merge ("merge feature", "pull"): "ACTION: Fast-forward",
  // "ACTION: Merge made by the 'mesh' strategy.". merge(REV) defaults it to "merge REV";
  // empty (continue_merge: a merge committed after its conflicts), "commit (merge): SUBJECT".
  std::string reflog_action;
};

struct PathMerge {
  std::string path;
  enum class How {
    OneSide,       // took the one side's change (or the change both made), renames too
    MeshMerged,    // both changed the mesh; merged cleanly (or by `favour`)
    Favoured,      // a content conflict settled by `favour`
    Unmerged,      // left for the user
  } how = How::OneSide;
  std::optional<std::string> renamed_from;  // the base path, when a side renamed it
  size_t identical_regions = 0;              // MeshMerged: regions both sides edited alike
  size_t conflicts_favoured = 0;             // MeshMerged with favour: conflicts settled
  // Both changed a mesh: the whole-mesh transform each side made, if any
  // (core::merge::MergeResult); the merge ran in the transformed frame.
  std::optional<core::geometry::Similarity> ours_transform, theirs_transform;
};

struct MergeResult {
  enum class Kind { UpToDate, FastForward, Merged, Conflicted, HookRefused } kind = Kind::UpToDate;
  std::optional<objects::ObjectId> old_head;
  objects::ObjectId theirs;
  std::optional<objects::ObjectId> base;
  std::optional<objects::ObjectId> commit;  // the merge commit (Merged) or new HEAD (FastForward)
  std::optional<std::string> branch;        // HEAD's branch, nullopt when detached
  std::string message;
  std::vector<PathMerge> paths;             // every path the merge changed in ours, by path
  std::vector<UnmergedPath> unmerged;       // Conflicted: what is left
  std::vector<PathChange> changes;          // Merged/FastForward: HEAD before -> after
  size_t files_written = 0, files_removed = 0;
};

// The options of the mesh merges `options` asks for: its matching and favour, and the
// attribute tolerance of the repository's config (vcs/repo/MergeTolerance.h, which
// raises Error(BadInput) for a bad value).
core::merge::MergeOptions mesh_merge_options(Repository& repo, const MergeOptions& options);

// Merges commit `theirs`; `label` names it in the message ("branch 'feature'",
// "remote-tracking branch 'origin/main'", "commit '1a2b3c4'"). Raises
// Error(BadRevision) on an unborn HEAD with no commit to fast-forward from, Error(Refused)
// when histories share nothing or a merge is already in progress, Error(WouldOverwrite).
MergeResult merge(Repository& repo, const objects::ObjectId& theirs, const std::string& label,
                  const MergeOptions& options, Progress* progress = nullptr);
// merge() for a revision in git's syntax, with git's label for it.
MergeResult merge(Repository& repo, const std::string& rev, const MergeOptions& options, Progress* progress = nullptr);

// The three-way part of merge(), for it and cherry-pick (vcs/ops/CherryPick.h): merges
// state.theirs into HEAD (which must be state.orig_head) against state.base, writes the
// index and work files, then commits (state.message; with state.pick one parent and
// theirs' author, no merge hooks, and Kind::UpToDate when HEAD has the change already)
// or stops with `state` recorded (Kind::Conflicted). `r` carries old_head, base, theirs
// and branch. Raises as merge() does.
MergeResult merge_three_way(Repository& repo, MergeResult r, MergeState state, const MergeOptions& options,
                            Progress* progress = nullptr);

// Commits the merge in progress from the index (options: message, signatures, verify,
// hook_env). Raises Error(Refused) when no merge is in progress, Error(Conflict) listing
// the paths still unmerged, Error(HookFailed) when pre-merge-commit says no.
MergeResult continue_merge(Repository& repo, const MergeOptions& options);

// Undoes the merge in progress: HEAD is where it was, the index is ORIG_HEAD's, every work
// file the merge wrote or removed is ORIG_HEAD's again, PATH.theirs files are gone and
// other work files are untouched. Raises Error(Refused) when no merge is in progress.
void abort_merge(Repository& repo);

struct ResolveChoice {
  std::optional<core::merge::Side> all;           // --ours / --theirs
  std::map<uint32_t, core::merge::Side> regions;  // --conflict N=ours|theirs
};
struct ResolveResult {
  bool resolved = false;           // every conflict of the path has a choice; it is staged
  std::vector<uint32_t> pending;   // conflict numbers still without a choice
  size_t faces = 0;                // the mesh now in the work tree
};
// Rewrites the work file of unmerged `path` (a repo path) with the chosen sides: a mesh is
// merged again with the choices recorded so far plus these; other kinds take the chosen
// side's whole file (or its deletion). When nothing is left to choose the path is staged
// and resolved. Raises Error(NotFound) for a path that is not unmerged, Error(BadInput)
// for a conflict number the path does not have or --conflict on a whole-file conflict.
ResolveResult resolve(Repository& repo, const std::string& path, const ResolveChoice& choice);

}  // namespace mvcs::vcs
