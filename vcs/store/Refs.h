// Branches, tags and HEAD, kept in the store's Refs table so they move in the same
// transaction as the objects they point to.
//
// A ref's value is either 64 hex digits (an object id) or "ref: NAME" (symbolic; only
// HEAD is symbolic). Names follow git's rules (valid_ref_name). Updates are
// compare-and-swap: update() raises Error(RefConflict) when the ref is not `expected`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/store/Backend.h"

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
  explicit Refs(Transaction& txn) : txn_(txn) {}

  std::optional<std::string> raw(std::string_view name) const;
  // Follows symbolic refs; nullopt for an unborn branch or a missing ref.
  std::optional<objects::ObjectId> resolve(std::string_view name) const;
  // HEAD's branch ("refs/heads/main"), or nullopt when HEAD is detached.
  std::optional<std::string> head_branch() const;
  // The same without refs/heads/ ("main").
  std::optional<std::string> head_branch_name() const;

  // Sets `name` to `id` if its current id is `expected` (nullopt: must not exist).
  void update(std::string_view name, const objects::ObjectId& id,
              const std::optional<objects::ObjectId>& expected);
  // Moves whatever HEAD points at (its branch, or HEAD itself when detached).
  void update_head(const objects::ObjectId& id, const std::optional<objects::ObjectId>& expected);
  void set_symbolic(std::string_view name, std::string_view target);
  void set_detached(std::string_view name, const objects::ObjectId& id);
  void remove(std::string_view name, const std::optional<objects::ObjectId>& expected);

  // Names (full, e.g. "refs/heads/main") and ids of direct refs under `prefix`.
  std::vector<std::pair<std::string, objects::ObjectId>> list(std::string_view prefix) const;

 private:
  Transaction& txn_;
};

}  // namespace mvcs::vcs
