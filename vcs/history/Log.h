// `mvcs log`: commits reachable from a revision, newest first.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "objects/Commit.h"
#include "objects/ObjectId.h"
#include "vcs/history/PathChange.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct LogOptions {
  // Where to start, in git's forms: REV (include it and its ancestors), ^REV (exclude
  // REV's ancestors), A..B (B's, not A's; an empty side is HEAD), A...B (either's, not
  // both's: the merge base's ancestors are excluded).
  std::vector<std::string> revisions{"HEAD"};
  size_t max_count = 0;             // 0: all
  bool first_parent = false;
  // Only commits that change a path these specs match (vcs/worktree/PathSpec.h: a file,
  // a directory and all below, or a glob like "*.png" where '*' also crosses '/').
  std::vector<std::string> paths;
  bool with_changes = false;        // fill LogEntry::changes (against the first parent)
  // With one path (one file): continue under the file's older name past a commit that
  // renamed it (vcs/history/RenameDetection.h); that commit's changes show both names.
  bool follow = false;
  // Filters, all of which a shown commit passes. `author` and `grep` are POSIX basic
  // regular expressions, as git's: `author` searched in "Name <email>" of the author,
  // `grep` in the message. Error(BadInput) for one that does not compile.
  std::optional<std::string> author, grep;
  bool ignore_case = false;         // for author and grep
  std::optional<int64_t> since, until;  // committer time, Unix seconds, inclusive
  std::optional<std::set<objects::ObjectId>> only;  // only these commits (a finer filter)
};

struct LogEntry {
  objects::ObjectId id;
  objects::Commit commit;
  std::vector<PathChange> changes;  // with LogOptions::with_changes; limited to the paths
};

// What `commit` changed against its first parent (everything, for a root commit).
std::vector<PathChange> commit_changes(Repository& repo, const objects::ObjectId& commit);

// In git's default order: by committer date, newest first, never a parent before its
// child. An unborn HEAD gives Error(BadRevision) as git does, as does a revision that
// names nothing.
std::vector<LogEntry> log(Repository& repo, const LogOptions& options);

}  // namespace mvcs::vcs
