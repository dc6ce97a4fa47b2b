#include "vcs/store/Refs.h"

#include "vcs/base/Error.h"

namespace mvcs::vcs {
using objects::ObjectId;

bool valid_ref_name(std::string_view n) {
  if (n.empty() || n == "@" || n.front() == '/' || n.back() == '/' || n.back() == '.' ||
      n.front() == '-' || n.find("..") != n.npos || n.find("//") != n.npos ||
      n.find("@{") != n.npos || n == "HEAD")
    return false;
  if (n.size() >= 5 && n.substr(n.size() - 5) == ".lock") return false;
  for (unsigned char c : n)
    if (c < 0x20 || c == 0x7F || c == ' ' || c == '~' || c == '^' || c == ':' || c == '?' ||
        c == '*' || c == '[' || c == '\\')
      return false;
  size_t start = 0;
  while (start <= n.size()) {
    size_t end = n.find('/', start);
    std::string_view part = n.substr(start, end == n.npos ? n.npos : end - start);
    if (part.empty() || part.front() == '.') return false;
    if (end == n.npos) break;
    start = end + 1;
  }
  return true;
}

std::string short_ref_name(std::string_view ref) {
  for (std::string_view p : {kBranchPrefix, kTagPrefix, kRemotePrefix})
    if (ref.size() > p.size() && ref.substr(0, p.size()) == p) return std::string(ref.substr(p.size()));
  return std::string(ref);
}

std::optional<std::string> Refs::raw(std::string_view name) const { return txn_.get(Table::Refs, name); }

std::optional<ObjectId> Refs::resolve(std::string_view name) const {
  std::string current(name);
  for (int depth = 0; depth < 5; ++depth) {
    auto v = raw(current);
    if (!v) return std::nullopt;
    if (v->rfind("ref: ", 0) == 0) {
      current = v->substr(5);
      continue;
    }
    auto id = ObjectId::from_hex(*v);
    if (!id) throw Error(ErrorCode::BadRevision, "ref " + current + " is corrupt");
    return id;
  }
  throw Error(ErrorCode::BadRevision, "ref " + std::string(name) + ": symbolic refs nest too deep");
}

std::optional<std::string> Refs::head_branch() const {
  auto v = raw(kHead);
  if (v && v->rfind("ref: ", 0) == 0) return v->substr(5);
  return std::nullopt;
}

std::optional<std::string> Refs::head_branch_name() const {
  auto b = head_branch();
  if (!b) return std::nullopt;
  return b->substr(kBranchPrefix.size());
}

void Refs::append_log(std::string_view name, const std::optional<ObjectId>& old_id, const ObjectId& new_id,
                      std::string_view reason) {
  if (!mover_ || !ref_is_logged(name)) return;
  RefLog(txn_).append(name, RefLogEntry{old_id, new_id, *mover_, std::string(reason)});
}

void Refs::update(std::string_view name, const ObjectId& id, const std::optional<ObjectId>& expected,
                  std::string_view reason) {
  auto v = raw(name);
  std::optional<ObjectId> current = v ? ObjectId::from_hex(*v) : std::nullopt;
  if (current != expected)
    throw Error(ErrorCode::RefConflict, "ref " + std::string(name) + " moved meanwhile (expected " +
                                            (expected ? expected->short_hex() : "none") + ", found " +
                                            (current ? current->short_hex() : "none") + ")");
  txn_.put(Table::Refs, name, id.hex());
  append_log(name, current, id, reason);
  if (head_branch() == name) append_log(kHead, current, id, reason);
}

void Refs::update_head(const ObjectId& id, const std::optional<ObjectId>& expected, std::string_view reason) {
  if (auto branch = head_branch()) return update(*branch, id, expected, reason);
  if (resolve(kHead) != expected) throw Error(ErrorCode::RefConflict, "HEAD moved meanwhile");
  txn_.put(Table::Refs, kHead, id.hex());
  append_log(kHead, expected, id, reason);
}

void Refs::set_symbolic(std::string_view name, std::string_view target, std::string_view reason) {
  std::optional<ObjectId> before = resolve(name);
  txn_.put(Table::Refs, name, "ref: " + std::string(target));
  if (auto after = resolve(name)) append_log(name, before, *after, reason);
}

void Refs::set_detached(std::string_view name, const ObjectId& id, std::string_view reason) {
  std::optional<ObjectId> before = raw(name) ? resolve(name) : std::nullopt;
  txn_.put(Table::Refs, name, id.hex());
  append_log(name, before, id, reason);
}

void Refs::remove(std::string_view name, const std::optional<ObjectId>& expected) {
  auto v = raw(name);
  if (!v) throw Error(ErrorCode::NotFound, "no ref " + std::string(name));
  if (expected && ObjectId::from_hex(*v) != expected)
    throw Error(ErrorCode::RefConflict, "ref " + std::string(name) + " moved meanwhile");
  txn_.erase(Table::Refs, name);
  RefLog(txn_).remove(name);
}

void Refs::rename(std::string_view from, std::string_view to, const std::optional<ObjectId>& expected,
                  std::string_view reason) {
  auto id = raw(from) ? resolve(from) : std::nullopt;
  if (!id) throw Error(ErrorCode::NotFound, "no ref " + std::string(from));
  auto current = raw(to) ? resolve(to) : std::nullopt;
  if (current != expected) throw Error(ErrorCode::RefConflict, "ref " + std::string(to) + " moved meanwhile");
  const bool was_head = head_branch() == from;
  RefLog(txn_).rename(from, to);
  txn_.erase(Table::Refs, from);
  txn_.put(Table::Refs, to, id->hex());
  append_log(to, id, *id, reason);
  if (was_head) {
    txn_.put(Table::Refs, kHead, "ref: " + std::string(to));
    append_log(kHead, id, *id, reason);
  }
}

void Refs::log_head(std::string_view reason) {
  if (auto id = resolve(kHead)) append_log(kHead, id, *id, reason);
}

std::vector<std::pair<std::string, ObjectId>> Refs::list(std::string_view prefix) const {
  std::vector<std::pair<std::string, ObjectId>> out;
  txn_.scan(Table::Refs, prefix, [&](std::string_view k, std::string_view v) {
    if (auto id = ObjectId::from_hex(v)) out.emplace_back(std::string(k), *id);
    return true;
  });
  return out;
}

}  // namespace mvcs::vcs
