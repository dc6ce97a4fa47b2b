// The messages of the sharing protocol, version 1 (docs/protocol.md).
//
// After connecting, the server speaks first with its advertisement:
//   T "mvcs-protocol 1"  T "bare 0|1"  T "push 0|1"  [T "head refs/heads/NAME"]
//   T "ref HEX NAME" ...  flush
// then the client sends one command:
//   fetch: T "fetch"  T "want HEX" ...  T "have HEX" ...  flush   -> server: pack
//   push:  T "push"   T "update OLDHEX|- NEWHEX NAME [force]" ... flush  pack
//                                                              -> server: T "ok" flush
//   or closes the connection. Either side reports failure with an 'E' frame.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/remote/Channel.h"

namespace mvcs::vcs {

inline constexpr int kProtocolVersion = 1;

struct Advertisement {
  int version = kProtocolVersion;
  bool bare = false;
  bool push_allowed = false;
  std::optional<std::string> head;  // the branch HEAD names ("refs/heads/main")
  std::vector<std::pair<std::string, objects::ObjectId>> refs;  // refs/heads/*, refs/tags/*

  std::optional<objects::ObjectId> find(const std::string& name) const;
};

void write_advertisement(Channel& c, const Advertisement& a);
// Raises Error(Refused) for another protocol version or a malformed advertisement.
Advertisement read_advertisement(Channel& c);

struct RefUpdate {
  std::string name;                     // refs/heads/X or refs/tags/X
  std::optional<objects::ObjectId> old_id;  // what the client saw; nullopt: absent
  objects::ObjectId new_id;
  bool force = false;
};

std::string format_update(const RefUpdate& u);
RefUpdate parse_update(const std::string& line);  // raises Error(Refused)

// Whether a ref may travel: refs/heads/NAME or refs/tags/NAME with a valid NAME.
bool shareable_ref(const std::string& name);

}  // namespace mvcs::vcs
