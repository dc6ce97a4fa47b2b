// `mvcs mv OLD NEW`: rename a tracked file or directory in the work tree and the index.
//
// The index entries keep their stored objects (a mesh is not parsed again), so the next
// commit records the same content id under the new path and `log --follow` sees the
// rename. Like git: NEW may be an existing directory (OLD moves into it); NEW must not
// exist otherwise (unless `force`, for files); OLD must be tracked. A mesh may not change
// format by extension (.obj -> .ply): that is a conversion, not a rename.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

// Renames and returns the (old, new) repo path of every moved file. One transaction for
// the index; the work-tree renames happen before it commits and are undone if it fails.
// Raises Error(NotFound) (OLD untracked), Error(AlreadyExists) (NEW exists),
// Error(Refused) (format change, moving a directory into itself), Error(BadPath).
std::vector<std::pair<std::string, std::string>> move(Repository& repo, const std::string& from,
                                                      const std::string& to, bool force = false);

}  // namespace mvcs::vcs
