// How commands print a 3DFlow summary: the human form (`log --summarize`, `summarize`)
// and the JSON form of `mvcs summarize --json` (docs/json.md).
#pragma once

#include <ostream>
#include <vector>

#include "commands/JsonWriter.h"
#include "vcs/history/PathSummary.h"

namespace mvcs::commands {

// One block per step: its commits (short id and subject), then +faces, -faces, the area
// change and the region (bounding box of the faces it adds or deletes).
void print_summary(std::ostream& out, const vcs::PathSummary& s, const std::vector<std::vector<uint32_t>>& steps);

// {"path","commits":[ids],"levels":[{"n","steps":[{"commits","faces_added",
//  "faces_deleted","area_added","area_deleted","bbox"}]}]}
void write_summary_json(JsonWriter& w, const vcs::PathSummary& s, const std::vector<size_t>& levels);

// The step counts a --steps list asks for, clamped to 1..commits, in the order asked.
std::vector<size_t> clamp_levels(const std::vector<size_t>& asked, size_t commits);

}  // namespace mvcs::commands
