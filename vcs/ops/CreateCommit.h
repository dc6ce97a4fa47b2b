// `mvcs commit`: record the index as a new commit on HEAD.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "objects/Commit.h"
#include "vcs/history/PathChange.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct CommitOptions {
  std::string message;       // with `amend`, empty keeps the amended commit's message
  objects::Signature author;
  objects::Signature committer;
  bool all = false;          // first stage modified and deleted tracked files (-a)
  bool allow_empty = false;
  // Replace HEAD's commit instead of adding a child: the new commit gets HEAD's parents,
  // and (unless reset_author) HEAD's author; the changes are counted against HEAD's
  // first parent. Raises Error(BadRevision) on an unborn branch.
  bool amend = false;
  bool reset_author = false;
  // Run the pre-commit, commit-msg and post-commit hooks (vcs/repo/Hooks.h). With verify
  // false (--no-verify) only post-commit runs.
  bool run_hooks = true;
  bool verify = true;
  std::vector<std::pair<std::string, std::string>> hook_env;  // added to the hooks' environment
  std::vector<objects::Operation> operations;
};

struct CommitResult {
  bool nothing_to_commit = false;  // the tree equals HEAD's; no commit was made
  objects::ObjectId id;
  std::optional<objects::ObjectId> parent;
  std::optional<std::string> branch;  // short name, or nullopt when detached
  std::vector<PathChange> changes;    // against the parent
  std::string message;                // as committed (after commit-msg)
};

// One transaction: staging (-a), objects, and the HEAD move (compare-and-swap) commit
// together or not at all. Raises Error(BadInput) for an empty message.
//
// With pre-commit or commit-msg installed (and verify), the index -a stages is written
// first so that the hooks see what will be committed; if a hook fails (Error(HookFailed))
// or anything after fails, the index is put back as it was: nothing changes. The message
// goes to .mvcs/COMMIT_EDITMSG for commit-msg, and is read back after it.
CommitResult create_commit(Repository& repo, const CommitOptions& options, Progress* progress = nullptr);

}  // namespace mvcs::vcs
