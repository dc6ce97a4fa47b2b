#include "vcs/remote/RemoteUrl.h"

#include <filesystem>

#include "vcs/base/Error.h"

namespace mvcs::vcs {

namespace {

int parse_port(const std::string& s, const std::string& url) {
  if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != s.npos)
    throw Error(ErrorCode::BadInput, "bad port in '" + url + "'");
  int p = std::stoi(s);
  if (p < 1 || p > 65535) throw Error(ErrorCode::BadInput, "bad port in '" + url + "'");
  return p;
}

void check_ssh(const RemoteUrl& u) {
  if (u.host.empty()) throw Error(ErrorCode::BadInput, "no host in '" + u.text + "'");
  if (u.host.front() == '-' || (!u.user.empty() && u.user.front() == '-'))
    throw Error(ErrorCode::Refused, "strange hostname '" + u.host + "' blocked (it begins with '-')");
  if (u.path.empty()) throw Error(ErrorCode::BadInput, "no path in '" + u.text + "'");
  if (u.path.front() == '-')
    throw Error(ErrorCode::Refused, "strange pathname '" + u.path + "' blocked (it begins with '-')");
}

// Splits "user@host[:port]" (the port only in URL form).
void split_authority(std::string auth, RemoteUrl& u, bool allow_port) {
  if (auto at = auth.rfind('@'); at != auth.npos) {
    u.user = auth.substr(0, at);
    auth = auth.substr(at + 1);
  }
  if (allow_port) {
    if (!auth.empty() && auth.front() == '[') {  // [ipv6]:port
      auto close = auth.find(']');
      if (close == auth.npos) throw Error(ErrorCode::BadInput, "bad host in '" + u.text + "'");
      u.host = auth.substr(1, close - 1);
      if (close + 1 < auth.size()) {
        if (auth[close + 1] != ':') throw Error(ErrorCode::BadInput, "bad host in '" + u.text + "'");
        u.port = parse_port(auth.substr(close + 2), u.text);
      }
      return;
    }
    if (auto colon = auth.rfind(':'); colon != auth.npos) {
      u.port = parse_port(auth.substr(colon + 1), u.text);
      auth = auth.substr(0, colon);
    }
  }
  u.host = auth;
}

}  // namespace

std::string absolute_local_url(const std::string& url) {
  RemoteUrl u = parse_remote_url(url);
  if (u.kind != RemoteUrl::Kind::Local || url.rfind("file://", 0) == 0) return url;
  return std::filesystem::absolute(u.path).lexically_normal().string();
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'') out += "'\\''";
    else out += c;
  }
  return out + "'";
}

RemoteUrl parse_remote_url(const std::string& url) {
  if (url.find_first_of(std::string("\n\r\0", 3)) != url.npos)
    throw Error(ErrorCode::Refused, "refusing a remote URL that contains a newline or NUL");
  if (url.empty()) throw Error(ErrorCode::BadInput, "empty remote URL");
  RemoteUrl u;
  u.text = url;
  auto scheme_end = url.find("://");
  if (scheme_end != url.npos && url.find('/') > scheme_end) {
    std::string scheme = url.substr(0, scheme_end), rest = url.substr(scheme_end + 3);
    if (scheme == "file") {
      if (rest.empty() || rest.front() != '/')
        throw Error(ErrorCode::BadInput, "file:// URLs need an absolute path: '" + url + "'");
      u.kind = RemoteUrl::Kind::Local;
      u.path = rest;
      return u;
    }
    auto slash = rest.find('/');
    if (slash == rest.npos) throw Error(ErrorCode::BadInput, "no path in '" + url + "'");
    std::string auth = rest.substr(0, slash);
    if (scheme == "ssh") {
      u.kind = RemoteUrl::Kind::Ssh;
      split_authority(auth, u, true);
      u.path = rest.substr(slash);
      // ssh://host/~/repo means the home directory, as in git.
      if (u.path.rfind("/~", 0) == 0) u.path = u.path.substr(1);
      check_ssh(u);
      return u;
    }
    if (scheme == "mvcs") {
      u.kind = RemoteUrl::Kind::Daemon;
      split_authority(auth, u, true);
      if (!u.user.empty()) throw Error(ErrorCode::BadInput, "mvcs:// URLs take no user: '" + url + "'");
      if (u.host.empty()) throw Error(ErrorCode::BadInput, "no host in '" + url + "'");
      if (u.port == 0) u.port = kDaemonPort;
      u.path = rest.substr(slash + 1);
      if (u.path.empty()) throw Error(ErrorCode::BadInput, "no path in '" + url + "'");
      return u;
    }
    throw Error(ErrorCode::BadInput, "unsupported URL scheme '" + scheme + "' in '" + url + "'");
  }
  auto colon = url.find(':');
  auto slash = url.find('/');
  if (colon != url.npos && (slash == url.npos || colon < slash) && colon > 0) {
    u.kind = RemoteUrl::Kind::Ssh;
    split_authority(url.substr(0, colon), u, false);
    u.path = url.substr(colon + 1);
    check_ssh(u);
    return u;
  }
  u.kind = RemoteUrl::Kind::Local;
  u.path = url;
  return u;
}

}  // namespace mvcs::vcs
