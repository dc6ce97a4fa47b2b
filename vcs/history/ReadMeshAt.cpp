#include "vcs/history/ReadMeshAt.h"

#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/worktree/PathSpec.h"

namespace mvcs::vcs {

namespace {

std::shared_ptr<const core::Mesh> load(RepoTransaction& t, const objects::ObjectId& commit, const std::string& path,
                                       const std::string& what) {
  FlatTree files = read_commit_files(t.store, commit);
  auto it = files.find(path);
  if (it == files.end()) {
    // A directory is a common slip: say so rather than "does not exist".
    auto below = path.empty() ? files.end() : files.lower_bound(path + "/");
    if (below != files.end() && path_below(below->first, path))
      throw Error(ErrorCode::BadInput, "'" + path + "' is a directory in " + what + ", not a mesh");
    throw Error(ErrorCode::NotFound, "path '" + path + "' does not exist in " + what);
  }
  if (it->second.kind != objects::EntryKind::Mesh)
    throw Error(ErrorCode::BadInput, "'" + path + "' in " + what + " is not a mesh (.obj, .ply, .off or .stl)");
  return t.chain.load(it->second.id);
}

}  // namespace

std::shared_ptr<const core::Mesh> read_mesh_at(Repository& repo, const objects::ObjectId& commit,
                                               const std::string& repo_path) {
  RepoTransaction t(repo, false);
  return load(t, commit, repo_path, "commit " + commit.hex().substr(0, 12));
}

std::shared_ptr<const core::Mesh> read_mesh_at(Repository& repo, std::string_view revision,
                                               const std::string& repo_path) {
  RepoTransaction t(repo, false);
  objects::ObjectId commit = resolve_commit(t.store, t.refs, revision);
  return load(t, commit, repo_path, "'" + std::string(revision) + "'");
}

}  // namespace mvcs::vcs
