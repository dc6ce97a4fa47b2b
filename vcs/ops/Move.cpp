#include "vcs/ops/Move.h"

#include "core/MeshFile.h"
#include "vcs/base/Error.h"
#include "vcs/worktree/PathSpec.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

std::vector<std::pair<std::string, std::string>> move(Repository& repo, const std::string& from,
                                                      const std::string& to_spec, bool force) {
  if (from.empty() || to_spec.empty()) throw Error(ErrorCode::BadPath, "cannot move the work tree itself");
  RepoTransaction t(repo, true);
  auto index = t.index.all();
  std::vector<std::pair<std::string, std::string>> moves;
  std::error_code ec;
  std::string to = to_spec;
  if (fs::is_directory(fs::symlink_status(repo.work_tree() / to, ec)))
    to = to + "/" + fs::path(from).filename().generic_string();
  if (path_matches(to, from)) throw Error(ErrorCode::Refused, "cannot move '" + from + "' into itself ('" + to + "')");
  for (const auto& [p, e] : index)
    if (path_matches(p, from)) moves.emplace_back(p, to + p.substr(from.size()));
  if (moves.empty()) throw Error(ErrorCode::NotFound, "not under version control, source=" + from + ", destination=" + to);
  bool is_dir = !(moves.size() == 1 && moves[0].first == from);
  if (is_dir && fs::exists(fs::symlink_status(repo.work_tree() / to, ec)))
    throw Error(ErrorCode::AlreadyExists, "destination exists, source=" + from + ", destination=" + to);
  for (const auto& [a, b] : moves) {
    if (!valid_repo_path(b)) throw Error(ErrorCode::BadPath, "'" + b + "' is not a valid path");
    check_path_length(b);
    if (core::format_from_path(a) != core::format_from_path(b))
      throw Error(ErrorCode::Refused, "'" + a + "' -> '" + b + "' changes the file's format by its extension; "
                                      "convert the file and add it instead");
    if (!fs::exists(fs::symlink_status(repo.work_tree() / a, ec)))
      throw Error(ErrorCode::NotFound, "bad source, source=" + a + ", destination=" + b);
    bool exists = fs::exists(fs::symlink_status(repo.work_tree() / b, ec)) || index.count(b);
    if (exists && !(force && !is_dir))
      throw Error(ErrorCode::AlreadyExists, "destination exists, source=" + a + ", destination=" + b);
    check_no_symlink_parents(repo.work_tree(), a);
    check_no_symlink_parents(repo.work_tree(), b);
  }
  for (const auto& [a, b] : moves) {
    IndexEntry e = index.at(a);
    t.index.remove(a);
    t.index.put(b, e);  // rename() keeps size, mtime and inode: the stat data stays valid
  }
  std::vector<std::pair<std::string, std::string>> done;
  auto undo = [&] {
    for (auto it = done.rbegin(); it != done.rend(); ++it) {
      std::error_code e2;
      fs::rename(repo.work_tree() / it->second, repo.work_tree() / it->first, e2);
    }
  };
  try {
    for (const auto& [a, b] : moves) {
      fs::path dst = repo.work_tree() / b;
      fs::create_directories(dst.parent_path());
      fs::rename(repo.work_tree() / a, dst);
      done.emplace_back(a, b);
    }
    t.commit();
  } catch (const fs::filesystem_error& err) {
    undo();
    throw Error(ErrorCode::Io, std::string("renaming failed: ") + err.what());
  } catch (...) {
    undo();
    throw;
  }
  // Directories the move emptied go, as in git.
  for (const auto& [a, b] : moves) {
    fs::path dir = (repo.work_tree() / a).parent_path();
    while (dir != repo.work_tree() && fs::is_empty(dir, ec) && !ec) {
      fs::remove(dir, ec);
      dir = dir.parent_path();
    }
  }
  return moves;
}

}  // namespace mvcs::vcs
