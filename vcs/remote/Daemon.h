// The daemon's side of one TCP client (`mvcs daemon`, docs/protocol.md, "Daemon").
//
// The client first sends T "mvcs-daemon 1 PATH", optionally T "token TOKEN", then a
// flush. PATH names a repository below the daemon's root: no ".." component, and its
// real path (symlinks resolved) must stay inside the root's real path, and so must its
// store's (.mvcs, and the config and LMDB files in it). Pushes are
// accepted only when the daemon allows them and the token equals its token (compared
// in constant time); otherwise the repository is served read-only. Sizes are capped by
// `limits` and the frame limits. The accept loop, one process per client, lives in the
// command; this is what each client's process runs.
#pragma once

#include <chrono>
#include <filesystem>
#include <string>

#include "vcs/remote/Channel.h"
#include "vcs/remote/ObjectPack.h"
#include "vcs/store/LmdbBackend.h"

namespace mvcs::vcs {

struct DaemonOptions {
  std::filesystem::path root;  // must exist
  bool allow_push = false;
  std::string token;           // required for pushes when allow_push (never empty then)
  PackLimits limits{uint64_t(4) << 30, uint64_t(1) << 24};
  // Each request (the client's greeting, then its command) must arrive within
  // request_timeout, and the whole connection end within connection_timeout, however
  // steadily the client trickles bytes (ServeOptions::request_timeout, Channel deadlines).
  std::chrono::seconds request_timeout{60};
  std::chrono::seconds connection_timeout{3600};
  // How each client's process opens its repository: many clients read one store at once.
  LmdbOptions store{.max_readers = kServerReaders};
};

struct DaemonClient {
  std::string path;          // as requested
  bool push_allowed = false;
  bool pushed = false;
  size_t objects_sent = 0, objects_received = 0;
};

// The repository directory PATH names below `root`. Raises Error(Refused) for a path
// that leaves the root (".." or a symlink, the repository's own or its store's) and
// Error(NotFound) for one that is absent.
std::filesystem::path confine_to_root(const std::filesystem::path& root, const std::string& path);

// Handles one client. Failures are sent to the client and raised.
DaemonClient serve_daemon_client(Channel& channel, const DaemonOptions& options);

// A listening TCP socket on ADDR:PORT (PORT 0: any; the bound port is stored in
// `bound_port`). Raises Error(Io).
int listen_tcp(const std::string& addr, int port, int& bound_port);

}  // namespace mvcs::vcs
