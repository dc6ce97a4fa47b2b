// How commands print merges: git's lines for `merge` and `pull`, the unmerged section of
// `status`, and the JSON form of an unmerged path (docs/json.md).
#pragma once

#include <array>
#include <string>

#include "commands/JsonWriter.h"
#include "vcs/Merge.h"

namespace mvcs::commands {

// "(x0, y0, z0) - (x1, y1, z1)", six significant digits.
std::string box_text(const std::array<double, 3>& lo, const std::array<double, 3>& hi);

// "conflict 2: base 12 faces, ours 10, theirs 14, box (...) - (...)" and the choice if any.
std::string conflict_line(const vcs::ConflictRecord& c);

// What `merge` and `pull` print for a merge result, to stdout. Returns the exit code:
// kOk when the merge is done (or nothing was to do), kNo when it stopped.
int print_merge(const vcs::MergeResult& r, bool quiet);

// {"path":..,"kind":"mesh|content|deleted by them|deleted by us","theirs_file":..,
//  "conflicts":[{"number","base_faces","ours_faces","theirs_faces","box_min","box_max","choice"}]}
void write_unmerged(JsonWriter& w, const vcs::UnmergedPath& u);

// The "Unmerged paths:" block of `status`.
void print_unmerged(const vcs::MergeState& s);

}  // namespace mvcs::commands
