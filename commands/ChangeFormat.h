// How commands print path changes: one human line per path, and the JSON form.
#pragma once

#include <string>
#include <vector>

#include "commands/JsonWriter.h"
#include "vcs/history/PathChange.h"

namespace mvcs::commands {

// "212 faces replaced or added, 180 removed" (meshes) or "" (blobs).
std::string face_counts(const vcs::PathChange& c);
// "vertex order changed", "face order changed", "formatting only"; "" for SameMesh::No.
const char* same_mesh_name(vcs::SameMesh s);
// "new file", "deleted", "modified".
std::string change_word(const vcs::PathChange& c);
// The note that says how faces are counted, printed once under any face counts.
extern const char* const kExactIdentityNote;
bool any_mesh(const std::vector<vcs::PathChange>& changes);

// {"path":..,"status":"added|deleted|modified","kind":"mesh|blob","faces_added":n,"faces_removed":n}
void write_change(JsonWriter& w, const vcs::PathChange& c);

// The --stat block: " path | counts" lines and a summary line.
std::string stat_block(const std::vector<vcs::PathChange>& changes);

}  // namespace mvcs::commands
