// Paths as the user typed them (relative to the current directory) as repo paths.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "commands/Identity.h"
#include "vcs/base/Error.h"
#include "vcs/repo/Repository.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::commands {

inline std::vector<std::string> repo_paths(const vcs::Repository& repo, const std::vector<std::string>& user) {
  std::vector<std::string> out;
  for (const auto& p : user) out.push_back(vcs::to_repo_path(repo.work_tree(), std::filesystem::current_path(), p));
  return out;
}

// The repository here, bare or not, for commands that need no work tree. Ref moves in one
// with a work tree are logged (git's core.logAllRefUpdates default), by who is running.
inline vcs::Repository open_here_any() {
  auto repo = vcs::Repository::open(std::filesystem::current_path());
  if (!repo.bare()) repo.set_ref_mover(reflog_identity(&repo.config()));
  return repo;
}
// The repository here; commands that need a work tree refuse a bare repository.
inline vcs::Repository open_here() {
  auto repo = open_here_any();
  if (repo.bare()) throw vcs::Error(vcs::ErrorCode::Refused, "this operation must be run in a work tree");
  return repo;
}

}  // namespace mvcs::commands
