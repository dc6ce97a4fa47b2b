// How commands print merges: git's lines for `merge` and `pull`, the unmerged section of
// `status`, and the JSON form of an unmerged path (docs/json.md).
#pragma once

#include <string>

#include "commands/JsonWriter.h"
#include "core/geometry/Box.h"
#include "vcs/ops/Merge.h"

namespace mvcs::commands {

// "(x0, y0, z0) - (x1, y1, z1)", six significant digits.
std::string box_text(const core::geometry::Box& box);

// "conflict 2: base 12 faces, ours 10, theirs 14, box (...) - (...)" and the choice if any.
std::string conflict_line(const vcs::ConflictRecord& c);

// The per-path lines of a three-way merge ("Auto-merging PATH (mesh regions)", the
// CONFLICT lines with each region conflict), to stdout: for merge and cherry-pick.
void print_merge_paths(const vcs::MergeResult& r, bool quiet);

// What `merge` and `pull` print for a merge result, to stdout. Returns the exit code:
// kOk when the merge is done (or nothing was to do), kNo when it stopped. `stat` false
// (merge -n/--no-stat): no diffstat after a fast-forward or a merge commit.
int print_merge(const vcs::MergeResult& r, bool quiet, bool stat = true);

// The fields every JSON form of a conflict has, written into an open object:
// "number","base_faces","ours_faces","theirs_faces","box_min","box_max". For
// core::merge::MergeConflict (merge-file) and vcs::ConflictRecord (status) alike.
template <class Conflict>
void write_conflict_fields(JsonWriter& w, const Conflict& c) {
  w.field("number", uint64_t(c.number))
      .field("base_faces", uint64_t(c.base_faces))
      .field("ours_faces", uint64_t(c.ours_faces))
      .field("theirs_faces", uint64_t(c.theirs_faces));
  w.key("box_min").begin_array().value(c.box.lo[0]).value(c.box.lo[1]).value(c.box.lo[2]).end_array();
  w.key("box_max").begin_array().value(c.box.hi[0]).value(c.box.hi[1]).value(c.box.hi[2]).end_array();
}

// {"path":..,"kind":"mesh|content|deleted by them|deleted by us","theirs_file":..,
//  "conflicts":[{"number","base_faces","ours_faces","theirs_faces","box_min","box_max","choice"}]}
void write_unmerged(JsonWriter& w, const vcs::UnmergedPath& u);

// The "Unmerged paths:" block of `status`.
void print_unmerged(const vcs::MergeState& s);

}  // namespace mvcs::commands
