#include "commands/RevisionPath.h"

#include <filesystem>

#include "vcs/worktree/WorkTree.h"

namespace mvcs::commands {
namespace fs = std::filesystem;

std::vector<RevisionPath> revision_path_readings(const vcs::Repository& repo, const std::string& target,
                                                 bool with_at_form) {
  std::vector<RevisionPath> out;
  const fs::path top = repo.bare() ? fs::current_path() : repo.work_tree();
  const fs::path cwd = repo.bare() ? top : fs::current_path();
  for (size_t c = target.find(':'); c != std::string::npos; c = target.find(':', c + 1)) {
    std::string rev = target.substr(0, c), path = target.substr(c + 1);
    if (rev.empty() || path.empty()) continue;
    bool relative = path.rfind("./", 0) == 0 || path.rfind("../", 0) == 0;
    out.push_back({rev, vcs::to_repo_path(top, relative ? cwd : top, path)});
  }
  if (!with_at_form) return out;
  for (size_t at = target.find('@'); at != std::string::npos; at = target.find('@', at + 1)) {
    std::string path = target.substr(0, at), rev = target.substr(at + 1);
    if (path.empty() || rev.empty()) continue;
    out.push_back({rev, vcs::to_repo_path(top, cwd, path)});
  }
  return out;
}

}  // namespace mvcs::commands
