// `mvcs fetch`: bring a remote's branches (and new tags) here, as tracking refs.
//
// Reads the remote's advertisement, asks for the tips it lacks (telling the remote every
// commit its own refs point at, so only missing objects come), receives the pack whole,
// then in ONE write transaction checks it (check_and_store_pack) and moves the refs:
// remote refs under Remote::src_prefix land under dst_prefix; tags the repository does
// not have yet are created (existing tags are never moved). A killed or failed fetch
// leaves the repository as it was.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/remote/Channel.h"
#include "vcs/remote/Connection.h"
#include "vcs/remote/ObjectPack.h"
#include "vcs/base/Progress.h"
#include "vcs/remote/Protocol.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct RefChange {
  std::string remote_ref, local_ref;
  std::optional<objects::ObjectId> old_id;  // nullopt: the local ref is new
  objects::ObjectId new_id;
  bool forced = false;  // not a fast-forward of what was there
};

struct FetchSpec {
  std::string src_prefix = "refs/heads/";
  std::string dst_prefix;  // empty: no refs are moved (objects only, e.g. pull URL BRANCH)
  bool tags = true;
  PackLimits limits;
};

struct FetchResult {
  Advertisement remote;
  std::vector<RefChange> updated;
  PackStats pack;
  size_t keyframes = 0;
  uint64_t bytes_in = 0, bytes_out = 0;  // on the wire, frames included
  std::string url;  // what fetch() connected to (a named remote's URL); empty from fetch_over()
};

// Fetches over an open channel (the server's advertisement not read yet).
FetchResult fetch_over(Repository& repo, Channel& channel, const FetchSpec& spec, Progress* progress = nullptr);

// Fetches from a configured remote (by name) or a URL. Raises Error(NotFound) for a name
// that is neither.
FetchResult fetch(Repository& repo, const std::string& remote_or_url, const ConnectOptions& connect,
                  Progress* progress = nullptr);

}  // namespace mvcs::vcs
