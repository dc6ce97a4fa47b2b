// A stored file named on the command line: git's REV:PATH, or the older PATH@REV.
//
// REV:PATH takes PATH from the top of the work tree, as git does, unless it starts with
// "./" or "../" (then from the current directory); PATH@REV takes it from the current
// directory. A path or a revision may itself hold ':' or '@' ("HEAD@{1}", "@~1"), so
// every split is tried, leftmost first, and the first whose revision resolves wins.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vcs/base/Error.h"
#include "vcs/repo/Repository.h"

namespace mvcs::commands {

struct RevisionPath {
  std::string revision;
  std::string repo_path;
};

// Every reading of `target` as a stored file, in the order they are tried; with
// `with_at_form` false only REV:PATH (for commands where "HEAD@{1}" names a commit).
// Empty when `target` has neither form. A bare repository takes paths from its top.
std::vector<RevisionPath> revision_path_readings(const vcs::Repository& repo, const std::string& target,
                                                 bool with_at_form = true);

// read(revision, repo_path) for the first reading whose revision resolves; other errors
// propagate. Raises the last Error(BadRevision) when none resolves, Error(BadInput) when
// `target` has neither form.
template <class Read>
auto read_revision_path(const vcs::Repository& repo, const std::string& target, Read&& read,
                        bool with_at_form = true) {
  std::optional<vcs::Error> last_bad_revision;
  for (const RevisionPath& r : revision_path_readings(repo, target, with_at_form)) {
    try {
      return read(r.revision, r.repo_path);
    } catch (const vcs::Error& e) {
      if (e.code() != vcs::ErrorCode::BadRevision) throw;
      last_bad_revision = e;
    }
  }
  if (last_bad_revision) throw *last_bad_revision;
  throw vcs::Error(vcs::ErrorCode::BadInput, "'" + target + "' is neither REVISION:PATH nor PATH@REVISION");
}

}  // namespace mvcs::commands
