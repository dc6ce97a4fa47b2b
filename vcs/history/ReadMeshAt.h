// The mesh stored at one path in one commit (`mvcs render REV:PATH` and other readers
// of old versions), and the file's committed bytes (`mvcs show REV:PATH`).
//
// Read-only: runs in its own read transaction. Raises Error(BadRevision) for a revision
// that names no commit, Error(NotFound) when the commit has no file at `repo_path`,
// Error(BadInput) when the file there is not a mesh, and Error(MissingObject) /
// CorruptObject for a damaged store.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "core/Mesh.h"
#include "objects/ObjectId.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

// `repo_path` is a repo path (see vcs/worktree/WorkTree.h, to_repo_path). The mesh is the caller's
// alone (shared only to avoid copying a large mesh out of the chain's cache).
std::shared_ptr<const core::Mesh> read_mesh_at(Repository& repo, const objects::ObjectId& commit,
                                               const std::string& repo_path);
// The same for a revision in git's syntax (vcs/repo/Revision.h); `revision` names it in errors.
std::shared_ptr<const core::Mesh> read_mesh_at(Repository& repo, std::string_view revision,
                                               const std::string& repo_path);

// The committed bytes of the file at `repo_path` (a mesh exactly as it was added, or a
// blob), for any kind of entry. Errors as above, without the "not a mesh" case.
std::string read_file_at(Repository& repo, std::string_view revision, const std::string& repo_path);

}  // namespace mvcs::vcs
