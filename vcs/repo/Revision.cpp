#include "vcs/repo/Revision.h"

#include <algorithm>
#include <cctype>
#include <vector>

#include "vcs/base/Error.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

namespace {

bool is_hex(std::string_view s) {
  for (char c : s)
    if (!std::isxdigit(static_cast<unsigned char>(c))) return false;
  return !s.empty();
}

std::optional<ObjectId> by_short_id(const ObjectStore& store, std::string_view hex) {
  if (hex.size() < 4 || hex.size() > 64 || !is_hex(hex)) return std::nullopt;
  if (hex.size() == 64) {
    auto id = ObjectId::from_hex(hex);
    if (id && store.has(*id)) return id;
    return std::nullopt;
  }
  std::string lower(hex);
  for (char& c : lower) c = char(std::tolower(static_cast<unsigned char>(c)));
  // Scan the raw keys sharing the whole bytes of the prefix, then filter on the rest.
  std::string padded = lower + std::string(64 - lower.size(), '0');
  ObjectId lo = *ObjectId::from_hex(padded);
  std::string raw_prefix(lo.raw().substr(0, lower.size() / 2));
  std::vector<ObjectId> found;
  store.for_each_id(raw_prefix, [&](const ObjectId& id) {
    if (id.hex().compare(0, lower.size(), lower) == 0) found.push_back(id);
    return found.size() < 2;
  });
  if (found.size() > 1)
    throw Error(ErrorCode::BadRevision, "short object id " + std::string(hex) + " is ambiguous");
  if (found.empty()) return std::nullopt;
  return found[0];
}

std::optional<ObjectId> by_name(const ObjectStore& store, const Refs& refs, std::string_view name) {
  if (name == "HEAD" || name == "@") {
    auto id = refs.resolve(kHead);
    if (!id) throw Error(ErrorCode::BadRevision, "HEAD does not point to a commit yet (no commits on this branch)");
    return id;
  }
  for (std::string candidate : {std::string(name), std::string(kBranchPrefix) + std::string(name),
                                std::string(kTagPrefix) + std::string(name), "refs/remotes/" + std::string(name)})
    if (candidate.rfind("refs/", 0) == 0)
      if (auto id = refs.resolve(candidate)) return id;
  return by_short_id(store, name);
}

// NAME@{N}: the value NAME had N moves ago, from its reflog (vcs/store/RefLog.h).
std::optional<ObjectId> by_reflog(const ObjectStore& store, const Refs& refs, std::string_view rev) {
  size_t at = rev.find("@{");
  if (at == rev.npos) return std::nullopt;
  std::string_view spec = rev.substr(at + 2);
  if (spec.empty() || spec.back() != '}')
    throw Error(ErrorCode::BadRevision, "bad revision '" + std::string(rev) + "'");
  spec.remove_suffix(1);
  if (spec.empty() || spec.size() > 9 || !std::all_of(spec.begin(), spec.end(), [](char c) { return c >= '0' && c <= '9'; }))
    throw Error(ErrorCode::BadRevision, "'" + std::string(rev) + "': only NAME@{N} (the N-th prior value) is supported");
  const size_t n = std::stoul(std::string(spec));
  std::string_view name = rev.substr(0, at);
  if ((name == "stash" || name == "refs/stash") && refs.raw("refs/stash")) {
    // The stash stack is the stash commits' third parents (vcs/ops/Stash.h), not a log.
    ObjectId id = *refs.resolve("refs/stash");
    for (size_t i = 0; i < n; ++i) {
      objects::Commit c = store.commit(id);
      if (c.parents.size() < 3) throw Error(ErrorCode::BadRevision, "stash@{" + std::to_string(n) + "} does not exist");
      id = c.parents[2];
    }
    return id;
  }
  const std::string ref = log_ref_for(refs, name, rev);
  std::vector<RefLogEntry> entries = refs.log(ref);
  if (n < entries.size()) return entries[n].new_id;
  if (n == entries.size() && !entries.empty() && entries.back().old_id) return entries.back().old_id;
  throw Error(ErrorCode::BadRevision, "log for '" + short_ref_name(ref) + "' only has " + std::to_string(entries.size()) +
                                          " entries");
}

ObjectId peel_to_commit(const ObjectStore& store, ObjectId id, std::string_view rev) {
  for (int i = 0; i < 16; ++i) {
    auto type = store.type_of(id);
    if (type == ObjectType::Commit) return id;
    if (type == ObjectType::Tag) {
      id = store.tag(id).object;
      continue;
    }
    throw Error(ErrorCode::BadRevision, "'" + std::string(rev) + "' does not name a commit");
  }
  throw Error(ErrorCode::BadRevision, "'" + std::string(rev) + "': tags nest too deep");
}

}  // namespace

std::string log_ref_for(const Refs& refs, std::string_view name, std::string_view rev) {
  if (name.empty()) return refs.head_branch().value_or(std::string(kHead));
  if (name == "HEAD" || name == "@") return std::string(kHead);
  for (std::string candidate : {std::string(name), std::string(kBranchPrefix) + std::string(name),
                                std::string(kRemotePrefix) + std::string(name)})
    if (candidate.rfind("refs/", 0) == 0 && refs.raw(candidate)) return candidate;
  throw Error(ErrorCode::BadRevision, "unknown revision '" + std::string(rev) + "'");
}

ObjectId resolve_object(const ObjectStore& store, const Refs& refs, std::string_view rev) {
  auto id = by_reflog(store, refs, rev);
  if (!id) id = by_name(store, refs, rev);
  if (!id) throw Error(ErrorCode::BadRevision, "unknown revision '" + std::string(rev) + "'");
  return *id;
}

ObjectId resolve_commit(const ObjectStore& store, const Refs& refs, std::string_view rev) {
  size_t cut = rev.find_first_of("~^");
  std::string_view base = rev.substr(0, cut);
  if (base.empty()) throw Error(ErrorCode::BadRevision, "bad revision '" + std::string(rev) + "'");
  ObjectId id = peel_to_commit(store, resolve_object(store, refs, base), rev);
  size_t i = cut == std::string_view::npos ? rev.size() : cut;
  while (i < rev.size()) {
    char op = rev[i++];
    size_t j = i;
    while (j < rev.size() && std::isdigit(static_cast<unsigned char>(rev[j]))) ++j;
    if (j - i > 6) throw Error(ErrorCode::BadRevision, "bad revision '" + std::string(rev) + "'");
    int n = j > i ? std::stoi(std::string(rev.substr(i, j - i))) : 1;
    i = j;
    if (op != '~' && op != '^') throw Error(ErrorCode::BadRevision, "bad revision '" + std::string(rev) + "'");
    if (op == '^' && n == 0) continue;
    for (int step = 0; step < (op == '~' ? n : 1); ++step) {
      objects::Commit c = store.commit(id);
      size_t parent = op == '~' ? 0 : size_t(n - 1);
      if (parent >= c.parents.size())
        throw Error(ErrorCode::BadRevision, "'" + std::string(rev) + "': commit " + id.short_hex() +
                                                " has no parent " + std::to_string(parent + 1));
      id = c.parents[parent];
    }
  }
  return id;
}

}  // namespace mvcs::vcs
