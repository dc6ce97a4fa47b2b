#include "vcs/remote/Protocol.h"

#include "vcs/base/Error.h"
#include "vcs/store/Refs.h"

namespace mvcs::vcs {
using objects::ObjectId;

namespace {
Error protocol_error(const std::string& what) { return Error(ErrorCode::Refused, "protocol error: " + what); }

ObjectId parse_id(const std::string& hex) {
  auto id = ObjectId::from_hex(hex);
  if (!id) throw protocol_error("bad object id '" + hex.substr(0, 80) + "'");
  return *id;
}
}  // namespace

std::optional<ObjectId> Advertisement::find(const std::string& name) const {
  for (const auto& [n, id] : refs)
    if (n == name) return id;
  return std::nullopt;
}

bool shareable_ref(const std::string& name) {
  for (std::string_view prefix : {kBranchPrefix, kTagPrefix})
    if (name.rfind(prefix, 0) == 0) return valid_ref_name(std::string_view(name).substr(prefix.size()));
  return false;
}

void write_advertisement(Channel& c, const Advertisement& a) {
  write_text(c, "mvcs-protocol " + std::to_string(kProtocolVersion));
  write_text(c, std::string("bare ") + (a.bare ? "1" : "0"));
  write_text(c, std::string("push ") + (a.push_allowed ? "1" : "0"));
  if (a.head) write_text(c, "head " + *a.head);
  for (const auto& [name, id] : a.refs) write_text(c, "ref " + id.hex() + " " + name);
  write_flush(c);
}

Advertisement read_advertisement(Channel& c) {
  Advertisement a;
  auto first = read_text(c);
  if (!first || first->rfind("mvcs-protocol ", 0) != 0) throw protocol_error("the remote is not an mvcs server");
  std::string v = first->substr(14);
  if (v != std::to_string(kProtocolVersion))
    throw Error(ErrorCode::Refused, "the remote speaks protocol version " + v.substr(0, 20) + "; this mvcs speaks " +
                                        std::to_string(kProtocolVersion));
  size_t count = 0;
  while (auto line = read_text(c)) {
    if (++count > (size_t(1) << 22)) throw protocol_error("too many refs");
    if (*line == "bare 0" || *line == "bare 1") a.bare = *line == "bare 1";
    else if (*line == "push 0" || *line == "push 1") a.push_allowed = *line == "push 1";
    else if (line->rfind("head ", 0) == 0) {
      std::string h = line->substr(5);
      if (shareable_ref(h)) a.head = h;
    } else if (line->rfind("ref ", 0) == 0 && line->size() > 4 + 64 + 1 && (*line)[68] == ' ') {
      std::string name = line->substr(69);
      // A name that could not be a ref here is dropped, never stored.
      if (shareable_ref(name)) a.refs.emplace_back(name, parse_id(line->substr(4, 64)));
    }
    // Unknown lines are for later versions' optional features.
  }
  return a;
}

std::string format_update(const RefUpdate& u) {
  return "update " + (u.old_id ? u.old_id->hex() : std::string("-")) + " " + u.new_id.hex() + " " + u.name +
         (u.force ? " force" : "");
}

RefUpdate parse_update(const std::string& line) {
  RefUpdate u;
  std::vector<std::string> w;
  size_t p = 0;
  while (p <= line.size()) {
    size_t q = line.find(' ', p);
    w.push_back(line.substr(p, q == line.npos ? line.npos : q - p));
    if (q == line.npos) break;
    p = q + 1;
  }
  if (w.size() < 4 || w.size() > 5 || w[0] != "update") throw protocol_error("bad update line");
  if (w[1] != "-") u.old_id = parse_id(w[1]);
  u.new_id = parse_id(w[2]);
  u.name = w[3];
  if (w.size() == 5) {
    if (w[4] != "force") throw protocol_error("bad update line");
    u.force = true;
  }
  if (!shareable_ref(u.name)) throw Error(ErrorCode::Refused, "refusing to update '" + u.name.substr(0, 200) + "': not a branch or tag name");
  return u;
}

}  // namespace mvcs::vcs
