#include "vcs/ops/Branches.h"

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
  t.refs.update(ref, id, std::nullopt);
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
  std::map<ObjectId, std::vector<std::string>> out;
  auto head_branch = t.refs.head_branch();
  if (!head_branch)
    if (auto head = t.refs.resolve(kHead)) out[*head].push_back("HEAD");
  for (auto& [ref, id] : t.refs.list(kBranchPrefix)) {
    std::string name = ref.substr(kBranchPrefix.size());
    if (head_branch == ref) out[id].insert(out[id].begin(), "HEAD -> " + name);
    else out[id].push_back(name);
  }
  for (auto& [ref, id] : t.refs.list(kTagPrefix)) {
    ObjectId target = t.store.type_of(id) == objects::ObjectType::Tag ? resolve_commit(t.store, t.refs, ref) : id;
    out[target].push_back("tag: " + ref.substr(kTagPrefix.size()));
  }
  return out;
}

}  // namespace mvcs::vcs
