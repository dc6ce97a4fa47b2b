// Branches, tags and HEAD, kept in the store's Refs table so they move in the same
// transaction as the objects they point to.
//
// A ref's value is either 64 hex digits (an object id) or "ref: NAME" (symbolic; only
// HEAD is symbolic). Names follow git's rules (valid_ref_name). Updates are
// compare-and-swap: update() raises Error(RefConflict) when the ref is not `expected`.
//
// Given who moves refs (`mover`, not owned, outliving this object), every move of a
// logged ref (vcs/store/RefLog.h) appends an entry with its `reason` to that ref's log in
// the same transaction, and a move of HEAD's branch to HEAD's log too, as git does.
// Without a mover (a bare repository, a server) nothing is logged.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/Signature.h"
#include "vcs/store/Backend.h"
#include "vcs/store/RefLog.h"

namespace mvcs::vcs {

inline constexpr std::string_view kHead = "HEAD";
inline constexpr std::string_view kBranchPrefix = "refs/heads/";
inline constexpr std::string_view kTagPrefix = "refs/tags/";
inline constexpr std::string_view kRemotePrefix = "refs/remotes/";  // refs/remotes/NAME/BRANCH

// git check-ref-format's rules for one branch or tag name (without refs/heads/).
bool valid_ref_name(std::string_view name);

// The name a ref is shown by: "main" for refs/heads/main, "v1" for refs/tags/v1,
// "origin/main" for refs/remotes/origin/main; any other name as it is.
std::string short_ref_name(std::string_view ref);

class Refs {
 public:
  explicit Refs(Transaction& txn, const objects::Signature* mover = nullptr) : txn_(txn), mover_(mover) {}

  std::optional<std::string> raw(std::string_view name) const;
  // Follows symbolic refs; nullopt for an unborn branch or a missing ref.
  std::optional<objects::ObjectId> resolve(std::string_view name) const;
  // HEAD's branch ("refs/heads/main"), or nullopt when HEAD is detached.
  std::optional<std::string> head_branch() const;
  // The same without refs/heads/ ("main").
  std::optional<std::string> head_branch_name() const;

  // Sets `name` to `id` if its current id is `expected` (nullopt: must not exist).
  // `reason` is the reflog message (git's: "commit: Add a leg", "reset: moving to HEAD~1").
  void update(std::string_view name, const objects::ObjectId& id, const std::optional<objects::ObjectId>& expected,
              std::string_view reason = {});
  // Moves whatever HEAD points at (its branch, or HEAD itself when detached).
  void update_head(const objects::ObjectId& id, const std::optional<objects::ObjectId>& expected,
                   std::string_view reason = {});
  // Points `name` (HEAD) at `target`; logs HEAD's move when `target` has a commit.
  void set_symbolic(std::string_view name, std::string_view target, std::string_view reason = {});
  void set_detached(std::string_view name, const objects::ObjectId& id, std::string_view reason = {});
  // Deletes `name` and its log.
  void remove(std::string_view name, const std::optional<objects::ObjectId>& expected);
  // Renames branch `from` to `to` (replacing `to`, which must be `expected`), moving its
  // log and appending `reason` to it; HEAD follows when it was on `from`.
  void rename(std::string_view from, std::string_view to, const std::optional<objects::ObjectId>& expected,
              std::string_view reason);
  // Appends an entry to HEAD's log without moving it (git's stash logs the reset it does).
  void log_head(std::string_view reason);

  // Names (full, e.g. "refs/heads/main") and ids of direct refs under `prefix`.
  std::vector<std::pair<std::string, objects::ObjectId>> list(std::string_view prefix) const;
  // `name`'s log, newest first (RefLog::read).
  std::vector<RefLogEntry> log(std::string_view name) const { return RefLog(txn_).read(name); }

 private:
  void append_log(std::string_view name, const std::optional<objects::ObjectId>& old_id,
                  const objects::ObjectId& new_id, std::string_view reason);

  Transaction& txn_;
  const objects::Signature* mover_;
};

}  // namespace mvcs::vcs
