// A connection to a remote repository over one of the transports (docs/protocol.md,
// "Transports"). The protocol on top is the same for all of them.
//
// - Local: the remote repository is opened here and served by a thread over a socket pair.
// - Ssh: runs `SSH [-p PORT] [USER@]HOST 'mvcs serve --stdio PATH'` (the remote command
//   one argument, PATH shell-quoted) with its stdin/stdout as the channel; its stderr is
//   ours. SSH is ConnectOptions::ssh_program (commands pass $MVCS_SSH; default "ssh").
//   It is executed directly, never through a shell (vcs/base/Subprocess.h); when it
//   cannot be started, open() raises Error(Io).
// - Daemon: a TCP connection; the client names PATH and (for pushes) its token first.
// The refusals of parse_remote_url() happen before any of this starts.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <thread>

#include "vcs/base/Subprocess.h"
#include "vcs/remote/Channel.h"
#include "vcs/remote/ObjectPack.h"
#include "vcs/remote/RemoteUrl.h"

namespace mvcs::vcs {

struct ConnectOptions {
  std::string ssh_program = "ssh";
  std::string remote_program = "mvcs";  // what ssh runs on the other side
  std::string token;                    // daemon push token (empty: none)
  // The local repository's own directory, so a remote naming it is refused (one
  // process must not open the same store twice).
  std::string self_dir;
  // What a fetch or clone accepts from the remote (a hostile server's pack is refused
  // once its declared sizes pass these; commands take max_bytes from transfer.maxpackmb).
  PackLimits limits;
};

class Connection {
 public:
  // Raises Error(Refused/BadInput) for a refused URL, Error(NotARepository) for a local
  // path that is not one, Error(Io) when the transport cannot start.
  static std::unique_ptr<Connection> open(const std::string& url, const ConnectOptions& options);
  ~Connection();  // closes the channel and waits for the thread or process behind it

  Channel& channel() { return *channel_; }
  const RemoteUrl& url() const { return url_; }

 private:
  Connection() = default;
  RemoteUrl url_;
  std::unique_ptr<Channel> channel_;
  std::optional<Subprocess> child_;
  std::thread server_;
};

}  // namespace mvcs::vcs
