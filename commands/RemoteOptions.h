// What the transfer commands take from the environment: the ssh program ($MVCS_SSH,
// default "ssh") and the daemon push token ($MVCS_TOKEN, or --token-file). Writes to a
// peer that has gone away must fail as errors, not kill mvcs, so SIGPIPE is ignored.
#pragma once

#include <signal.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "vcs/remote/Connection.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

// The first line of a token file, without surrounding white space.
inline std::string read_token_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw vcs::Error(vcs::ErrorCode::NotFound, "cannot read the token file " + file);
  std::string line;
  std::getline(in, line);
  size_t b = line.find_first_not_of(" \t\r"), e = line.find_last_not_of(" \t\r");
  std::string token = b == std::string::npos ? "" : line.substr(b, e - b + 1);
  if (token.empty()) throw vcs::Error(vcs::ErrorCode::BadInput, file + ": the token file is empty");
  return token;
}

inline vcs::ConnectOptions connect_options(const std::string& token_file = "") {
  ::signal(SIGPIPE, SIG_IGN);
  vcs::ConnectOptions o;
  if (const char* ssh = std::getenv("MVCS_SSH"); ssh && *ssh) o.ssh_program = ssh;
  if (!token_file.empty()) o.token = read_token_file(token_file);
  else if (const char* t = std::getenv("MVCS_TOKEN"); t && *t) o.token = t;
  return o;
}

}  // namespace mvcs::commands
