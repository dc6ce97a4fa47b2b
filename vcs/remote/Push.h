// `mvcs push`: send local branches (and with --tags, tags) to a remote.
//
// Checks first, on the client, what the server would refuse (non-fast-forward without
// force, an existing tag, a remote that accepts no pushes) with git's messages; then
// sends the ref updates with the values it saw advertised (the server applies them only
// if the refs still have those values) and the objects the remote lacks. On success the
// local tracking refs of a named remote move to what was pushed.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/remote/Channel.h"
#include "vcs/remote/Connection.h"
#include "vcs/remote/ObjectPack.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct PushSpec {
  std::string local_ref;   // refs/heads/X or refs/tags/X here
  std::string remote_ref;  // where it goes on the remote
  bool force = false;
};

struct PushedRef {
  std::string local_ref, remote_ref;
  std::optional<objects::ObjectId> old_id;
  objects::ObjectId new_id;
  bool up_to_date = false, forced = false;
};

struct PushResult {
  std::vector<PushedRef> refs;
  PackStats pack;
  uint64_t bytes_in = 0, bytes_out = 0;
  std::string url;  // what push() connected to (a named remote's URL); empty from push_over()
  bool sent() const { return pack.objects > 0 || !all_up_to_date(); }
  bool all_up_to_date() const {
    for (const auto& r : refs)
      if (!r.up_to_date) return false;
    return true;
  }
};

// The PushSpec of `mvcs push REMOTE [ARG]`, ARG being BRANCH or LOCAL:REMOTE (a name
// without "refs/" is a branch) or empty for `current`, HEAD's branch. nullopt when ARG is
// empty and HEAD is detached but `tags` are pushed; Error(Refused) when neither.
std::optional<PushSpec> push_spec(const std::string& arg, const std::optional<std::string>& current, bool tags,
                                  bool force);

// Pushes over an open channel. `tags`: also every local tag. Raises Error(Refused) with
// git's "! [rejected] ..." messages, Error(RefConflict) when a ref moved meanwhile.
PushResult push_over(Repository& repo, Channel& channel, const std::vector<PushSpec>& specs, bool tags,
                     bool force_tags, Progress* progress = nullptr);

// Pushes to a configured remote or a URL; a named remote's tracking refs follow.
PushResult push(Repository& repo, const std::string& remote_or_url, const std::vector<PushSpec>& specs, bool tags,
                const ConnectOptions& connect, Progress* progress = nullptr);

}  // namespace mvcs::vcs
