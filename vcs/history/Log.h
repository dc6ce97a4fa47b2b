// `mvcs log`: commits reachable from a revision, newest first.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/Commit.h"
#include "objects/ObjectId.h"
#include "vcs/history/PathChange.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct LogOptions {
  std::string revision = "HEAD";
  size_t max_count = 0;             // 0: all
  bool first_parent = false;
  std::optional<std::string> path;  // only commits that change this path (or below it)
  bool with_changes = false;        // fill LogEntry::changes (against the first parent)
  // With `path` (one file): continue under the file's older name past a commit that
  // renamed it (vcs/history/RenameDetection.h); that commit's changes show both names.
  bool follow = false;
};

struct LogEntry {
  objects::ObjectId id;
  objects::Commit commit;
  std::vector<PathChange> changes;  // with LogOptions::with_changes; limited to `path`
};

// What `commit` changed against its first parent (everything, for a root commit).
std::vector<PathChange> commit_changes(Repository& repo, const objects::ObjectId& commit);

// In git's default order: by committer date, newest first, never a parent before its
// child. An unborn HEAD gives Error(BadRevision) as git does.
std::vector<LogEntry> log(Repository& repo, const LogOptions& options);

}  // namespace mvcs::vcs
