#include "vcs/ops/Branches.h"

#include <algorithm>
#include <set>
#include <vector>

#include "vcs/base/Error.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/history/CommitWalk.h"

namespace mvcs::vcs {
using objects::ObjectId;


bool is_ancestor(Repository& repo, const ObjectId& ancestor, const ObjectId& descendant) {
  RepoTransaction t(repo, false);
  return reaches(t.store, descendant, ancestor);
}

std::vector<BranchInfo> list_branches(Repository& repo) {
  RepoTransaction t(repo, false);
  auto current = t.refs.head_branch();
  std::vector<BranchInfo> out;
  for (auto& [ref, id] : t.refs.list(kBranchPrefix))
    out.push_back({ref.substr(kBranchPrefix.size()), id, current == ref});
  return out;
}

std::optional<ObjectId> detached_head(Repository& repo) {
  RepoTransaction t(repo, false);
  if (t.refs.head_branch()) return std::nullopt;
  return t.refs.resolve(kHead);
}

ObjectId create_branch(Repository& repo, const std::string& name, const std::string& start) {
  if (!valid_ref_name(name)) throw Error(ErrorCode::BadRevision, "'" + name + "' is not a valid branch name");
  RepoTransaction t(repo, true);
  std::string ref = std::string(kBranchPrefix) + name;
  if (t.refs.raw(ref)) throw Error(ErrorCode::AlreadyExists, "a branch named '" + name + "' already exists");
  ObjectId id = resolve_commit(t.store, t.refs, start);
  // git names HEAD's branch when the start is HEAD: "branch: Created from main".
  const std::string from = start == "HEAD" ? t.refs.head_branch_name().value_or(start) : start;
  t.refs.update(ref, id, std::nullopt, "branch: Created from " + from);
  t.commit();
  return id;
}

ObjectId delete_branch(Repository& repo, const std::string& name, bool force) {
  RepoTransaction t(repo, true);
  std::string ref = std::string(kBranchPrefix) + name;
  auto id = t.refs.resolve(ref);
  if (!id || !t.refs.raw(ref)) throw Error(ErrorCode::NotFound, "branch '" + name + "' not found");
  if (t.refs.head_branch() == ref)
    throw Error(ErrorCode::Refused, "cannot delete branch '" + name + "': it is the current branch");
  if (!force) {
    auto head = t.refs.resolve(kHead);
    if (!head || !reaches(t.store, *head, *id))
      throw Error(ErrorCode::Refused, "the branch '" + name + "' is not fully merged; use -D to delete it anyway");
  }
  t.refs.remove(ref, id);
  t.commit();
  return *id;
}

void rename_branch(Repository& repo, const std::string& old_name, const std::string& new_name, bool force) {
  if (!valid_ref_name(new_name)) throw Error(ErrorCode::BadRevision, "'" + new_name + "' is not a valid branch name");
  RepoTransaction t(repo, true);
  const std::string from = std::string(kBranchPrefix) + old_name, to = std::string(kBranchPrefix) + new_name;
  auto id = t.refs.raw(from) ? t.refs.resolve(from) : std::nullopt;
  if (!id) throw Error(ErrorCode::NotFound, "no branch named '" + old_name + "'");
  if (from == to) return;
  auto existing = t.refs.resolve(to);
  if (existing && !force) throw Error(ErrorCode::AlreadyExists, "a branch named '" + new_name + "' already exists");
  if (existing && t.refs.head_branch() == to)
    throw Error(ErrorCode::Refused, "cannot force update the current branch '" + new_name + "'");
  t.refs.rename(from, to, existing, "Branch: renamed " + from + " to " + to);
  t.commit();
  Config& c = repo.config();
  const std::string old_prefix = "branch." + old_name + ".";
  std::vector<std::pair<std::string, std::string>> moved;
  for (const auto& [key, value] : c.entries())
    if (key.rfind(old_prefix, 0) == 0) moved.emplace_back(key.substr(old_prefix.size()), value);
  if (moved.empty()) return;
  for (const auto& [rest, value] : moved) {
    c.unset(old_prefix + rest);
    c.set("branch." + new_name + "." + rest, value);
  }
  c.save();
}

std::optional<objects::Tag> annotated_tag(Repository& repo, const std::string& rev) {
  RepoTransaction t(repo, false);
  const std::string ref = rev.rfind(kTagPrefix, 0) == 0 ? rev : std::string(kTagPrefix) + rev;
  // A branch of the same name wins, as in revisions (vcs/repo/Revision.h).
  if (ref != rev && t.refs.raw(std::string(kBranchPrefix) + rev)) return std::nullopt;
  auto id = t.refs.raw(ref) ? t.refs.resolve(ref) : std::nullopt;
  if (!id || t.store.type_of(*id) != objects::ObjectType::Tag) return std::nullopt;
  return t.store.tag(*id);
}

std::vector<TagInfo> list_tags(Repository& repo) {
  RepoTransaction t(repo, false);
  std::vector<TagInfo> out;
  for (auto& [ref, id] : t.refs.list(kTagPrefix)) {
    TagInfo i{ref.substr(kTagPrefix.size()), id, id, false};
    if (t.store.type_of(id) == objects::ObjectType::Tag) {
      i.annotated = true;
      i.commit = resolve_commit(t.store, t.refs, ref);
    }
    out.push_back(i);
  }
  return out;
}

ObjectId create_tag(Repository& repo, const std::string& name, const std::string& rev,
                    const std::optional<std::string>& message, const objects::Signature& tagger) {
  if (!valid_ref_name(name)) throw Error(ErrorCode::BadRevision, "'" + name + "' is not a valid tag name");
  RepoTransaction t(repo, true);
  std::string ref = std::string(kTagPrefix) + name;
  if (t.refs.raw(ref)) throw Error(ErrorCode::AlreadyExists, "tag '" + name + "' already exists");
  ObjectId target = resolve_commit(t.store, t.refs, rev);
  if (message) {
    objects::Tag tag{target, objects::ObjectType::Commit, name, tagger, *message};
    if (tag.message.empty() || tag.message.back() != '\n') tag.message += '\n';
    target = t.store.put(objects::ObjectType::Tag, objects::encode_tag(tag));
  }
  t.refs.update(ref, target, std::nullopt);
  t.commit();
  return target;
}

ObjectId delete_tag(Repository& repo, const std::string& name) {
  RepoTransaction t(repo, true);
  std::string ref = std::string(kTagPrefix) + name;
  auto raw = t.refs.raw(ref);
  if (!raw) throw Error(ErrorCode::NotFound, "tag '" + name + "' not found");
  ObjectId id = *ObjectId::from_hex(*raw);
  t.refs.remove(ref, id);
  t.commit();
  return id;
}

std::map<ObjectId, std::vector<std::string>> ref_decorations(Repository& repo) {
  RepoTransaction t(repo, false);
  // git's order: HEAD first, then the refs by full name, last first.
  std::map<ObjectId, std::vector<std::pair<std::string, std::string>>> named;
  auto head_branch = t.refs.head_branch();
  for (auto& [ref, id] : t.refs.list(kBranchPrefix))
    if (head_branch != ref) named[id].emplace_back(ref, ref.substr(kBranchPrefix.size()));
  for (auto& [ref, id] : t.refs.list(kRemotePrefix)) named[id].emplace_back(ref, short_ref_name(ref));
  for (auto& [ref, id] : t.refs.list(kTagPrefix)) {
    ObjectId target = t.store.type_of(id) == objects::ObjectType::Tag ? resolve_commit(t.store, t.refs, ref) : id;
    named[target].emplace_back(ref, "tag: " + ref.substr(kTagPrefix.size()));
  }
  std::map<ObjectId, std::vector<std::string>> out;
  if (auto head = t.refs.resolve(kHead))
    out[*head].push_back(head_branch ? "HEAD -> " + head_branch->substr(kBranchPrefix.size()) : "HEAD");
  for (auto& [id, refs] : named) {
    std::sort(refs.begin(), refs.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (auto& [ref, label] : refs) out[id].push_back(label);
  }
  return out;
}

}  // namespace mvcs::vcs
