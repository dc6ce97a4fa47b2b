// `mvcs clean`: removes untracked files from the work tree, as git clean does.
//
// Untracked: not in the index. Left alone: ignored files (.mvcsignore) unless
// `ignored_too` (-x); files inside an untracked directory (one holding no tracked file)
// unless `directories` (-d), which removes such a directory whole, or only its
// removable files when it holds ignored ones that stay (a path naming the directory
// itself, or files inside it, does the same without -d, as in git); a directory holding a repository
// of its own (.mvcs), always; .mvcs itself, always. `paths` (repo paths, as
// vcs/worktree/PathSpec.h matches them) limit what is considered.
#pragma once

#include <string>
#include <vector>

#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct CleanOptions {
  bool directories = false;  // -d
  bool ignored_too = false;  // -x
  bool dry_run = false;      // -n: say what would go, remove nothing
  std::vector<std::string> paths;
};

// What was (or, dry_run, would be) removed: sorted repo paths, a directory with a
// trailing '/'. Raises Error(Io) naming the path that could not be removed (those before
// it are gone).
std::vector<std::string> clean(Repository& repo, const CleanOptions& options);

}  // namespace mvcs::vcs
