#include "vcs/worktree/WorkTree.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <map>
#include <set>

#include "objects/Tree.h"
#include "vcs/base/Error.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

bool valid_repo_path(std::string_view path) {
  if (path.empty()) return false;
  size_t start = 0;
  for (;;) {
    size_t end = path.find('/', start);
    if (!objects::valid_entry_name(path.substr(start, end == path.npos ? path.npos : end - start))) return false;
    if (end == path.npos) return true;
    start = end + 1;
  }
}

void check_path_length(const std::string& repo_path) {
  if (repo_path.size() <= objects::kMaxPathBytes) return;
  throw Error(ErrorCode::BadPath, "'" + repo_path + "' is " + std::to_string(repo_path.size()) +
                                      " bytes long; mvcs stores paths of up to " +
                                      std::to_string(objects::kMaxPathBytes) + " bytes");
}

std::string to_repo_path(const fs::path& work_tree, const fs::path& cwd, const fs::path& user_path) {
  fs::path abs = (user_path.is_absolute() ? user_path : cwd / user_path).lexically_normal();
  fs::path root = work_tree.lexically_normal();
  fs::path rel = abs.lexically_relative(root);
  std::string s = rel.generic_string();
  if (s == ".") return "";
  while (!s.empty() && s.back() == '/') s.pop_back();
  if (rel.empty() || s.rfind("..", 0) == 0)
    throw Error(ErrorCode::BadPath, "'" + user_path.string() + "' is outside the repository at " + root.string());
  if (s == ".mvcs" || s.rfind(".mvcs/", 0) == 0)
    throw Error(ErrorCode::BadPath, "'" + user_path.string() + "' is inside the repository's .mvcs directory");
  if (!valid_repo_path(s)) throw Error(ErrorCode::BadPath, "'" + user_path.string() + "' is not a valid path");
  return s;
}

std::vector<std::string> list_work_files(const fs::path& work_tree, const std::string& under) {
  std::vector<std::string> out;
  if (!under.empty()) check_no_symlink_parents(work_tree, under + "/x");
  fs::path start = under.empty() ? work_tree : work_tree / under;
  std::error_code ec;
  if (fs::is_regular_file(fs::symlink_status(start, ec))) return {under};
  if (!fs::is_directory(fs::symlink_status(start, ec))) return out;
  for (auto it = fs::recursive_directory_iterator(start, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const fs::path& p = it->path();
    if (p.filename() == ".mvcs") {
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file(ec) || it->is_symlink(ec)) continue;
    std::string rel = p.lexically_relative(work_tree).generic_string();
    if (valid_repo_path(rel)) out.push_back(rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

void check_no_symlink_parents(const fs::path& work_tree, const std::string& repo_path) {
  fs::path p = work_tree;
  fs::path rel(repo_path);
  for (auto it = rel.begin(); it != rel.end(); ++it) {
    if (std::next(it) == rel.end()) break;
    p /= *it;
    std::error_code ec;
    if (fs::is_symlink(fs::symlink_status(p, ec)))
      throw Error(ErrorCode::BadPath, "'" + repo_path + "' lies beyond a symbolic link (" +
                                          p.lexically_relative(work_tree).generic_string() + ")");
  }
}

bool stat_file(const fs::path& file, FileStat& out, bool& executable) {
  struct stat st;
  if (lstat(file.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  out.size = uint64_t(st.st_size);
  out.mtime_ns = int64_t(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
  out.inode = uint64_t(st.st_ino);
  executable = (st.st_mode & S_IXUSR) != 0;
  return true;
}

void remove_stale_temporaries(const fs::path& work_tree, const std::vector<std::string>& repo_paths) {
  std::map<std::string, std::set<std::string>> by_dir;  // directory -> names written there
  for (const std::string& p : repo_paths) {
    size_t slash = p.rfind('/');
    by_dir[slash == std::string::npos ? "" : p.substr(0, slash)].insert(
        slash == std::string::npos ? p : p.substr(slash + 1));
  }
  static constexpr std::string_view kTmp = ".mvcs-tmp-";
  for (const auto& [dir, names] : by_dir) {
    std::error_code ec;
    for (auto it = fs::directory_iterator(dir.empty() ? work_tree : work_tree / dir, ec);
         !ec && it != fs::directory_iterator(); it.increment(ec)) {
      std::string name = it->path().filename().string();
      size_t at = name.rfind(kTmp);
      if (at == std::string::npos || !names.count(name.substr(0, at))) continue;
      std::string_view n = std::string_view(name).substr(at + kTmp.size());
      if (n.empty() || n.find_first_not_of("0123456789") != std::string_view::npos) continue;
      std::error_code rm;
      if (it->is_regular_file(rm) && !it->is_symlink(rm)) fs::remove(it->path(), rm);
    }
  }
}

void remove_work_file(const fs::path& work_tree, const std::string& repo_path) {
  check_no_symlink_parents(work_tree, repo_path);
  std::error_code ec;
  fs::path p = work_tree / repo_path;
  fs::remove(p, ec);
  for (p = p.parent_path(); p != work_tree && p.lexically_relative(work_tree).generic_string() != ".";
       p = p.parent_path()) {
    if (!fs::is_empty(p, ec) || ec) break;
    fs::remove(p, ec);
  }
}

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace mvcs::vcs
