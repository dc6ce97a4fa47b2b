// `mvcs reset`: move HEAD's branch, and with it the index and the work tree (git's modes).
//
//   soft:  only HEAD (its branch) moves; index and work tree stay.
//   mixed: HEAD moves and the index becomes REV's tree; work files stay (the default).
//   hard:  HEAD, index and work tree become REV's: tracked files REV lacks are deleted,
//          untracked files are kept unless REV has a file at their path.
// `reset REV -- PATH...` moves nothing but the index entries of PATH (they become REV's,
// or are unstaged where REV lacks them); it is `restore --staged --source REV`.
// Each call is one transaction; work files are written before it commits (as switch does).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/store/FlatTree.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

enum class ResetMode { Soft, Mixed, Hard };

struct ResetResult {
  objects::ObjectId commit;                   // where HEAD now is
  std::string subject;                        // its message's first line
  std::optional<objects::ObjectId> previous;  // where it was (nullopt: unborn)
  size_t files_written = 0, files_removed = 0;  // hard only
};

// Raises Error(BadRevision) for a REV that names no commit (an unborn HEAD included).
ResetResult reset(Repository& repo, const std::string& rev, ResetMode mode, Progress* progress = nullptr);

// Within `t`: makes the index (and with `hard`, the work tree) hold `target`, as the
// mixed and hard modes do; counts written and removed files into `counts`. HEAD is not
// touched. For other operations that reset as one step of theirs (stash).
void reset_index_and_work(Repository& repo, RepoTransaction& t, const FlatTree& target, bool hard,
                          ResetResult& counts, Progress* progress = nullptr);

// Whether `rev` names a commit (for telling `reset REV` from `reset PATH`, as git does).
bool names_commit(Repository& repo, const std::string& rev);

// Resets the index entries of `paths` (repo paths: files or directories) to REV's
// (nullopt: HEAD, which may be unborn: then the paths are unstaged). Returns them.
// Raises Error(NotFound) for a path that matches nothing in REV or the index.
std::vector<std::string> reset_paths(Repository& repo, const std::optional<std::string>& rev,
                                     const std::vector<std::string>& paths);

}  // namespace mvcs::vcs
