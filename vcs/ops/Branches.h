// `mvcs branch` and `mvcs tag`: named refs.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/Signature.h"
#include "objects/Tag.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct BranchInfo {
  std::string name;
  objects::ObjectId commit;
  bool current = false;
};

std::vector<BranchInfo> list_branches(Repository& repo);
// The commit HEAD points at when it is detached, else nullopt.
std::optional<objects::ObjectId> detached_head(Repository& repo);
// Raises Error(AlreadyExists), Error(BadRevision) for a bad name or start point.
objects::ObjectId create_branch(Repository& repo, const std::string& name, const std::string& start);
// Refuses the current branch, and (unless `force`) a branch not merged into HEAD.
objects::ObjectId delete_branch(Repository& repo, const std::string& name, bool force);

// git branch -m: OLD becomes NEW, HEAD follows when it is on OLD, and OLD's settings
// (branch.OLD.*, its upstream) move with it. Raises Error(NotFound) for no OLD,
// Error(AlreadyExists) when NEW exists (unless `force`), Error(BadRevision) for a bad NEW.
void rename_branch(Repository& repo, const std::string& old_name, const std::string& new_name, bool force);

struct TagInfo {
  std::string name;
  objects::ObjectId target;  // the tag object (annotated) or the commit
  objects::ObjectId commit;  // what it peels to
  bool annotated = false;
};

std::vector<TagInfo> list_tags(Repository& repo);
// The tag object `rev` names when it names an annotated tag (a tag name or refs/tags/...),
// else nullopt: for `show TAG`.
std::optional<objects::Tag> annotated_tag(Repository& repo, const std::string& rev);
// A lightweight tag, or with a message an annotated tag object signed by `tagger`.
objects::ObjectId create_tag(Repository& repo, const std::string& name, const std::string& rev,
                             const std::optional<std::string>& message, const objects::Signature& tagger);
objects::ObjectId delete_tag(Repository& repo, const std::string& name);

// Names to show beside commits: "HEAD -> main", "main", "tag: v1", "origin/main", "HEAD"
// when detached.
std::map<objects::ObjectId, std::vector<std::string>> ref_decorations(Repository& repo);

// Whether `ancestor` is reachable from `descendant` (or equal).
bool is_ancestor(Repository& repo, const objects::ObjectId& ancestor, const objects::ObjectId& descendant);

}  // namespace mvcs::vcs
