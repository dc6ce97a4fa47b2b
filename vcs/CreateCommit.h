// `mvcs commit`: record the index as a new commit on HEAD.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/Commit.h"
#include "vcs/PathChange.h"
#include "vcs/Progress.h"
#include "vcs/Repository.h"

namespace mvcs::vcs {

struct CommitOptions {
  std::string message;
  objects::Signature author;
  objects::Signature committer;
  bool all = false;          // first stage modified and deleted tracked files (-a)
  bool allow_empty = false;
  std::vector<objects::Operation> operations;
};

struct CommitResult {
  bool nothing_to_commit = false;  // the tree equals HEAD's; no commit was made
  objects::ObjectId id;
  std::optional<objects::ObjectId> parent;
  std::optional<std::string> branch;  // short name, or nullopt when detached
  std::vector<PathChange> changes;    // against the parent
};

// One transaction: staging (-a), objects, and the HEAD move (compare-and-swap) commit
// together or not at all. Raises Error(BadInput) for an empty message.
CommitResult create_commit(Repository& repo, const CommitOptions& options, Progress* progress = nullptr);

}  // namespace mvcs::vcs
