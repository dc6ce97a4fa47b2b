// `mvcs revert REV`: a new commit on HEAD that undoes what REV changed (against its parent).
//
// Per path REV changed:
//  - nothing changed it since (HEAD has REV's version): HEAD gets REV's parent's version,
//    exactly (or loses the path REV added);
//  - HEAD already has the parent's version: nothing to do;
//  - a mesh changed since: REV's face change is inverted on HEAD's version
//    (vcs/ops/InvertChange.h): the faces REV added are removed, the faces it deleted restored;
//  - otherwise (a blob changed since, a path deleted or re-created since, or faces REV
//    added are gone): Error(Conflict) naming the paths; nothing changes.
// Like git, it refuses (Error(WouldOverwrite)) when the index differs from HEAD or a path
// it must write has local changes. The message is git's: `Revert "SUBJECT"` and
// `This reverts commit ID.`. One transaction; work files are written before it commits.
#pragma once

#include <string>

#include "objects/Signature.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct RevertOptions {
  objects::Signature author, committer;
};

struct RevertResult {
  objects::ObjectId reverted;
  CommitResult commit;  // nothing_to_commit when HEAD already lacks REV's changes
  size_t faces_removed = 0, faces_restored = 0;  // by inversion (meshes changed since)
  std::vector<std::string> inverted;  // paths whose change was inverted, not just reset
};

// Raises Error(BadRevision), Error(Refused) for a merge commit, Error(Conflict),
// Error(WouldOverwrite).
RevertResult revert(Repository& repo, const std::string& rev, const RevertOptions& options);

}  // namespace mvcs::vcs
