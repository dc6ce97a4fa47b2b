#include "vcs/ops/Clean.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "vcs/base/Error.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/worktree/IgnoreRules.h"
#include "vcs/worktree/PathSpec.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
namespace {

namespace fs = std::filesystem;

std::string parent_of(const std::string& path) {
  auto slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash);
}

// The outermost directory above `file` that holds no tracked file, or "" when its own
// directory holds one (or it sits at the top).
std::string untracked_top(const std::string& file, const std::set<std::string>& tracked_dirs) {
  std::string top;
  for (std::string d = parent_of(file); !d.empty(); d = parent_of(d))
    if (!tracked_dirs.count(d)) top = d;
    else break;
  return top;
}

}  // namespace

std::vector<std::string> clean(Repository& repo, const CleanOptions& o) {
  if (repo.bare()) throw Error(ErrorCode::Refused, "this operation must be run in a work tree");
  std::set<std::string> tracked, tracked_dirs;
  {
    RepoTransaction t(repo, false);
    for (const auto& [p, e] : t.index.all()) {
      tracked.insert(p);
      for (std::string d = parent_of(p); !d.empty(); d = parent_of(d)) tracked_dirs.insert(d);
    }
  }
  const fs::path top = repo.work_tree();
  std::vector<std::string> listing = list_work_files(top);
  IgnoreRules ignore = IgnoreRules::load(top, listing);
  // Per untracked directory: its removable files, and whether anything in it must stay.
  struct Dir {
    std::vector<std::string> files;
    bool keeps = false;
  };
  std::map<std::string, Dir> dirs;
  std::set<std::string> out;
  for (const std::string& f : listing) {
    if (tracked.count(f)) continue;
    bool keep = !o.ignored_too && ignore.ignored(f);
    bool wanted = path_matches_any(f, o.paths);
    std::string d = untracked_top(f, tracked_dirs);
    if (d.empty()) {
      if (wanted && !keep) out.insert(f);
      continue;
    }
    Dir& dir = dirs[d];
    if (wanted && !keep) dir.files.push_back(f);
    else dir.keeps = true;
  }
  for (auto& [d, dir] : dirs) {
    if (fs::exists(fs::symlink_status(top / d / ".mvcs"))) continue;  // a repository of its own
    // As git: a directory named exactly goes without -d; without -d, only files named
    // inside it go.
    bool named = std::find(o.paths.begin(), o.paths.end(), d) != o.paths.end();
    if (!o.directories && !named) {
      for (const std::string& f : dir.files)
        for (const std::string& spec : o.paths)
          if (path_below(spec, d) && path_matches(f, spec)) out.insert(f);
      continue;
    }
    if (!dir.keeps) out.insert(d + "/");
    else out.insert(dir.files.begin(), dir.files.end());
  }
  if (o.dry_run) return {out.begin(), out.end()};
  for (const std::string& p : out) {
    std::error_code ec;
    if (p.back() == '/') {
      fs::remove_all(top / p.substr(0, p.size() - 1), ec);
      if (ec) throw Error(ErrorCode::Io, "cannot remove '" + p + "': " + ec.message());
    } else {
      check_no_symlink_parents(top, p);
      remove_work_file(top, p);
    }
  }
  return {out.begin(), out.end()};
}

}  // namespace mvcs::vcs
