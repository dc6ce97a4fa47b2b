// What the transfer commands take from the environment: the ssh program ($MVCS_SSH,
// default "ssh"), the daemon push token ($MVCS_TOKEN, or --token-file), and the largest
// pack they accept (transfer.maxpackmb). Writes to a
// peer that has gone away must fail as errors, not kill mvcs, so SIGPIPE is ignored.
#pragma once

#include <signal.h>

#include <charconv>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <string>

#include "commands/Identity.h"
#include "vcs/remote/Connection.h"
#include "vcs/base/Error.h"
#include "vcs/repo/Repository.h"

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

// transfer.maxpackmb (the repository's config, then the global one): the most object
// bytes, in MiB, a fetch or clone accepts from a remote; default vcs::PackLimits's.
inline uint64_t max_pack_bytes(vcs::Repository* repo) {
  std::optional<std::string> v;
  if (repo) v = repo->config().get("transfer.maxpackmb");
  if (!v) v = global_config().get("transfer.maxpackmb");
  if (!v) return vcs::PackLimits{}.max_bytes;
  uint64_t mb = 0;
  auto [end, ec] = std::from_chars(v->data(), v->data() + v->size(), mb);
  if (ec != std::errc() || end != v->data() + v->size() || mb == 0 || mb > (uint64_t(1) << 40))
    throw vcs::Error(vcs::ErrorCode::BadInput, "transfer.maxpackmb: '" + *v + "' is not a number of MiB");
  return mb << 20;
}

// `repo`: the repository the transfer is for (nullptr for clone), whose config may set
// transfer.maxpackmb.
inline vcs::ConnectOptions connect_options(const std::string& token_file = "", vcs::Repository* repo = nullptr) {
  ::signal(SIGPIPE, SIG_IGN);
  vcs::ConnectOptions o;
  o.limits.max_bytes = max_pack_bytes(repo);
  if (const char* ssh = std::getenv("MVCS_SSH"); ssh && *ssh) o.ssh_program = ssh;
  if (!token_file.empty()) o.token = read_token_file(token_file);
  else if (const char* t = std::getenv("MVCS_TOKEN"); t && *t) o.token = t;
  return o;
}

}  // namespace mvcs::commands
