// Paths as the user typed them (relative to the current directory) as repo paths.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vcs/Repository.h"
#include "vcs/WorkTree.h"

namespace mvcs::commands {

inline std::vector<std::string> repo_paths(const vcs::Repository& repo, const std::vector<std::string>& user) {
  std::vector<std::string> out;
  for (const auto& p : user) out.push_back(vcs::to_repo_path(repo.work_tree(), std::filesystem::current_path(), p));
  return out;
}

inline vcs::Repository open_here() { return vcs::Repository::open(std::filesystem::current_path()); }

}  // namespace mvcs::commands
