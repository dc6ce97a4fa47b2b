// The server side of one connection (`mvcs serve --stdio`, the daemon, local paths):
// advertise the refs, then answer one fetch or accept one push.
//
// A push is received whole into memory, then checked and applied in one write
// transaction (check_and_store_pack, then the ref updates): the objects and every ref
// move together, or nothing does. Refused, changing nothing: pushes when !allow_push;
// a ref that is not what the client saw (it moved meanwhile); a non-fast-forward update
// without force; an existing tag without force; the checked-out branch of a non-bare
// repository. Failures are sent to the client as an 'E' frame and raised here too.
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "vcs/remote/Channel.h"
#include "vcs/remote/ObjectPack.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct ServeOptions {
  bool allow_push = true;
  // Said to a client whose push is refused for want of permission.
  std::string push_refusal = "this server does not accept pushes";
  PackLimits limits;
  // When set, each of the client's requests (its command with the wants and haves or
  // the ref updates that follow it) must arrive within this time; packs are bounded by
  // the channel's connection deadline only (Channel::set_request_deadline).
  std::optional<std::chrono::seconds> request_timeout;
};

struct ServeResult {
  bool pushed = false;  // a push was applied
  size_t objects_sent = 0, objects_received = 0;
};

// Serves one client over `channel` until it closes or one command is done.
ServeResult serve(Repository& repo, Channel& channel, const ServeOptions& options);

// The advertisement `repo` makes to a client.
struct Advertisement;
Advertisement advertise(Repository& repo, bool push_allowed);

}  // namespace mvcs::vcs
