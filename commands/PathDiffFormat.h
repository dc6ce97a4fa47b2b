// How `mvcs diff` and `mvcs log -p` print what vcs::diff found: the one-line summary per
// path, git's --name-only, --name-status and --stat forms, and the per-path block of -p.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "vcs/history/Diff.h"

namespace mvcs::commands {

// "added", "deleted", "renamed", "modified".
const char* diff_status_name(vcs::PathChange::Kind k);

// "ship.obj: vertex order changed (the same mesh)", "...: formatting only (...)".
std::string same_mesh_line(const std::string& path, vcs::SameMesh s);

// "ship.obj: +212 faces, ...": the mesh diff's summary, or for other files the sizes.
std::string diff_summary_line(const vcs::PathDiff& d);

// git diff --name-status: "M\tpath", "A\tpath", "D\tpath", "R<score>\told\tnew", the score
// the share of faces (of bytes, for other files: 100 or 0) the two sides keep.
std::string name_status_line(const vcs::PathDiff& d);

// git diff --stat: " path | N +++--~" per path (meshes, by the matched diff: faces added
// '+', deleted '-', and '~' vertices moved and elements with new attributes; other files:
// "Bin OLD -> NEW bytes"), then " N files changed, X faces added(+), Y faces deleted(-),
// Z elements moved or changed(~)" (the counts that are not 0).
void print_diff_stat(std::ostream& out, const std::vector<vcs::PathDiff>& diffs, const std::string& prefix = "");

// One path's block under `log -p`: "diff --mvcs a/OLD b/NEW", then the summary line for a
// mesh, or git's "Binary files a/OLD and b/NEW differ" for any other file.
void print_patch(std::ostream& out, const vcs::PathDiff& d, const std::string& prefix = "");

}  // namespace mvcs::commands
