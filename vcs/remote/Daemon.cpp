#include "vcs/remote/Daemon.h"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>

#include "vcs/base/Error.h"
#include "vcs/repo/Repository.h"
#include "vcs/remote/Serve.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

namespace {

bool same_secret(const std::string& a, const std::string& b) {
  unsigned char diff = a.size() == b.size() ? 0 : 1;
  for (size_t i = 0; i < a.size(); ++i) diff |= uint8_t(a[i]) ^ uint8_t(i < b.size() ? b[i] : 0);
  return diff == 0;
}

// Whether `p` is `root` or below it (both real paths).
bool inside(const fs::path& root, const fs::path& p) {
  auto r = root.begin(), q = p.begin();
  for (; r != root.end(); ++r, ++q)
    if (q == p.end() || *q != *r) return false;
  return true;
}

}  // namespace

fs::path confine_to_root(const fs::path& root, const std::string& path) {
  std::string rel = path;
  while (!rel.empty() && rel.front() == '/') rel.erase(0, 1);
  if (rel.empty() || rel.size() > 4096 || rel.find('\0') != rel.npos || rel.front() == '~')
    throw Error(ErrorCode::Refused, "bad repository path '" + path.substr(0, 200) + "'");
  for (const auto& part : fs::path(rel))
    if (part == "..") throw Error(ErrorCode::Refused, "repository path '" + path + "' leaves the daemon's root");
  std::error_code ec;
  fs::path real_root = fs::canonical(root, ec);
  if (ec) throw Error(ErrorCode::Io, "the daemon's root " + root.string() + ": " + ec.message());
  fs::path real = fs::canonical(real_root / rel, ec);
  if (ec) throw Error(ErrorCode::NotFound, "no repository '" + path + "' here");
  auto leaves = [&] { return Error(ErrorCode::Refused, "repository path '" + path + "' leaves the daemon's root"); };
  if (!inside(real_root, real)) throw leaves();
  // The store too: a directory inside the root whose .mvcs, or whose store's files, are
  // symbolic links to elsewhere would serve (and take pushes into) a repository outside.
  fs::path store = fs::exists(fs::symlink_status(real / ".mvcs", ec)) ? real / ".mvcs" : real;
  for (const char* name : {"", "config", "data.mdb", "lock.mdb", "open.lock", "write.lock"}) {
    fs::path f = *name ? store / name : store;
    if (!fs::exists(fs::symlink_status(f, ec))) continue;
    fs::path resolved = fs::canonical(f, ec);
    if (ec || !inside(real_root, resolved)) throw leaves();
  }
  return real;
}

DaemonClient serve_daemon_client(Channel& c, const DaemonOptions& o) {
  DaemonClient d;
  bool serving = false;  // serve() reports its own failures
  auto now = Channel::Clock::now();
  c.set_connection_deadline(now + o.connection_timeout);
  c.set_request_deadline(now + o.request_timeout);
  try {
    auto first = read_text(c);
    if (!first || first->rfind("mvcs-daemon ", 0) != 0) throw Error(ErrorCode::Refused, "protocol error: not an mvcs client");
    std::string rest = first->substr(12);
    auto sp = rest.find(' ');
    if (sp == rest.npos || rest.substr(0, sp) != "1")
      throw Error(ErrorCode::Refused, "this daemon speaks daemon protocol 1 only");
    d.path = rest.substr(sp + 1);
    std::string token;
    while (auto line = read_text(c)) {
      if (line->rfind("token ", 0) == 0) token = line->substr(6);
      // Unknown request lines are later versions' options.
    }
    c.set_request_deadline(std::nullopt);
    d.push_allowed = o.allow_push && !o.token.empty() && !token.empty() && same_secret(token, o.token);
    fs::path dir = confine_to_root(o.root, d.path);
    Repository repo = Repository::open_at(dir, o.store);
    ServeOptions so;
    so.allow_push = d.push_allowed;
    so.push_refusal = !o.allow_push ? "this daemon is read-only (started without --allow-push)"
                      : token.empty() ? "pushing needs a token (set MVCS_TOKEN or use --token-file)"
                      : d.push_allowed ? ""
                                       : "the push token is wrong";
    so.limits = o.limits;
    so.request_timeout = o.request_timeout;
    serving = true;
    ServeResult r = serve(repo, c, so);
    d.pushed = r.pushed;
    d.objects_sent = r.objects_sent;
    d.objects_received = r.objects_received;
  } catch (const Error& e) {
    if (!serving) {
      try {
        write_error(c, e.what());
      } catch (...) {
      }
    }
    throw;
  }
  return d;
}

int listen_tcp(const std::string& addr, int port, int& bound_port) {
  addrinfo hints{}, *res = nullptr;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  int rc = ::getaddrinfo(addr.empty() ? nullptr : addr.c_str(), std::to_string(port).c_str(), &hints, &res);
  if (rc != 0) throw Error(ErrorCode::Io, "cannot resolve " + addr + ": " + gai_strerror(rc));
  int fd = -1;
  std::string why = "no address";
  for (addrinfo* a = res; a; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) == 0 && ::listen(fd, 64) == 0) break;
    why = std::strerror(errno);
    ::close(fd);
    fd = -1;
  }
  ::freeaddrinfo(res);
  if (fd < 0) throw Error(ErrorCode::Io, "cannot listen on " + addr + ":" + std::to_string(port) + ": " + why);
  sockaddr_storage ss{};
  socklen_t len = sizeof ss;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&ss), &len);
  char serv[16];
  ::getnameinfo(reinterpret_cast<sockaddr*>(&ss), len, nullptr, 0, serv, sizeof serv, NI_NUMERICSERV);
  bound_port = std::atoi(serv);
  return fd;
}

}  // namespace mvcs::vcs
