// Where a remote repository is, parsed from what the user typed (docs/protocol.md,
// "Transports").
//
//   /abs/path, ./rel/path, path/with/no/colon, file:///abs/path   -> Local
//   host:path, user@host:path, ssh://[user@]host[:port]/path        -> Ssh
//   mvcs://host[:port]/path                                         -> Daemon (port 9419)
//
// Like git, "a:b" is ssh only when there is no '/' before the colon. Refused outright
// (Error(Refused), before anything is run or connected): any URL containing a newline,
// CR or NUL, and ssh hosts or paths beginning with '-' (they would be taken for options).
#pragma once

#include <string>

namespace mvcs::vcs {

inline constexpr int kDaemonPort = 9419;

struct RemoteUrl {
  enum class Kind { Local, Ssh, Daemon } kind = Kind::Local;
  std::string user;  // ssh only, may be empty
  std::string host;
  int port = 0;      // 0: the transport's default
  std::string path;  // local: a file-system path; ssh: as the remote shell sees it; daemon: below its root
  std::string text;  // as given
};

// Raises Error(Refused) for the refusals above and Error(BadInput) for what does not parse.
RemoteUrl parse_remote_url(const std::string& url);

// A local URL as an absolute path (relative paths are taken from the current
// directory); other URLs unchanged. For what is saved in the config.
std::string absolute_local_url(const std::string& url);

// `s` as one POSIX-shell word: single-quoted, with each ' written as '\''.
std::string shell_quote(const std::string& s);

}  // namespace mvcs::vcs
