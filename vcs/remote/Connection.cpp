#include "vcs/remote/Connection.h"

#include <netdb.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <vector>

#include "vcs/base/Error.h"
#include "vcs/repo/Repository.h"
#include "vcs/remote/Serve.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

namespace {

std::unique_ptr<Channel> connect_tcp(const RemoteUrl& u) {
  addrinfo hints{}, *res = nullptr;
  hints.ai_socktype = SOCK_STREAM;
  int rc = ::getaddrinfo(u.host.c_str(), std::to_string(u.port).c_str(), &hints, &res);
  if (rc != 0) throw Error(ErrorCode::Io, "cannot resolve " + u.host + ": " + gai_strerror(rc));
  int fd = -1;
  std::string why;
  for (addrinfo* a = res; a; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) continue;
    if (::connect(fd, a->ai_addr, a->ai_addrlen) == 0) break;
    why = std::strerror(errno);
    ::close(fd);
    fd = -1;
  }
  ::freeaddrinfo(res);
  if (fd < 0) throw Error(ErrorCode::Io, "cannot connect to " + u.host + ":" + std::to_string(u.port) + ": " + why);
  return std::make_unique<FdChannel>(fd, fd);
}

}  // namespace

std::unique_ptr<Connection> Connection::open(const std::string& text, const ConnectOptions& o) {
  std::unique_ptr<Connection> c(new Connection());
  c->url_ = parse_remote_url(text);
  const RemoteUrl& u = c->url_;
  switch (u.kind) {
    case RemoteUrl::Kind::Local: {
      auto repo = std::make_shared<Repository>(Repository::open_at(u.path));
      std::error_code ec;
      if (!o.self_dir.empty() && fs::equivalent(repo->dir(), o.self_dir, ec))
        throw Error(ErrorCode::Refused, "the remote '" + text + "' is this repository itself");
      int sv[2];
      if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0)
        throw Error(ErrorCode::Io, std::string("socketpair: ") + std::strerror(errno));
      c->channel_ = std::make_unique<FdChannel>(sv[0], sv[0]);
      c->server_ = std::thread([repo, fd = sv[1]] {
        FdChannel ch(fd, fd);
        try {
          serve(*repo, ch, ServeOptions{});
        } catch (...) {
          // Reported to the client in an 'E' frame, or the client hung up.
        }
      });
      break;
    }
    case RemoteUrl::Kind::Ssh: {
      std::vector<std::string> args{o.ssh_program};
      if (u.port) {
        args.push_back("-p");
        args.push_back(std::to_string(u.port));
      }
      args.push_back(u.user.empty() ? u.host : u.user + "@" + u.host);
      args.push_back(o.remote_program + " serve --stdio " + shell_quote(u.path));
      SpawnOptions so;
      so.argv = std::move(args);
      so.in = so.out = ChildStream::Pipe;
      so.what = "the ssh program '" + o.ssh_program + "'";
      c->child_.emplace(so);
      int to_child = c->child_->take_stdin();
      c->channel_ = std::make_unique<FdChannel>(c->child_->take_stdout(), to_child);
      break;
    }
    case RemoteUrl::Kind::Daemon: {
      c->channel_ = connect_tcp(u);
      write_text(*c->channel_, "mvcs-daemon 1 " + u.path);
      if (!o.token.empty()) write_text(*c->channel_, "token " + o.token);
      write_flush(*c->channel_);
      break;
    }
  }
  return c;
}

Connection::~Connection() {
  channel_.reset();  // EOF for the other side
  if (server_.joinable()) server_.join();
  child_.reset();  // waits for it
}

}  // namespace mvcs::vcs
