#include <netdb.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "commands/Commands.h"
#include "commands/RemoteOptions.h"
#include "vcs/remote/Daemon.h"
#include "vcs/remote/DaemonSlots.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

namespace {

// One process per client: a client that crashes or hangs harms no other, and no two
// clients share a store opened in one process.
void handle_client(int fd, const vcs::DaemonOptions& o, int timeout_s) {
  timeval tv{timeout_s, 0};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  ::setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &tv, sizeof tv);
  vcs::FdChannel channel(fd, fd);
  try {
    vcs::DaemonClient c = vcs::serve_daemon_client(channel, o);
    std::fprintf(stderr, "mvcs daemon[%d]: %s: %s (sent %zu objects, received %zu)\n", int(::getpid()), c.path.c_str(),
                 c.pushed ? "push applied" : "served", c.objects_sent, c.objects_received);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mvcs daemon[%d]: client failed: %s\n", int(::getpid()), e.what());
    std::fflush(stderr);
    ::_exit(kError);
  }
  std::fflush(stderr);
  ::_exit(kOk);
}

}  // namespace

int cmd_daemon(Args& a) {
  CLI::App app{"Serve the repositories below --root over TCP (mvcs://HOST:PORT/PATH). Read-only unless "
               "--allow-push with --token-file.", "daemon"};
  std::string listen = "0.0.0.0:9419", root, token_file;
  bool quiet = false, allow_push = false;
  int max_clients = 256, max_per_address = 64, timeout_s = 120, request_timeout_s = 60, connection_timeout_s = 3600;
  uint64_t max_pack_mb = 4096;
  app.add_option("--listen", listen, "ADDR:PORT to listen on (PORT 0: any free port)");
  app.add_option("--root", root, "Directory holding the served repositories")->required();
  app.add_flag("--allow-push", allow_push, "Accept pushes from clients presenting the token");
  app.add_option("--token-file", token_file, "File whose first line is the push token");
  app.add_option("--max-clients", max_clients, "Clients served at once (more are turned away)");
  app.add_option("--max-per-address", max_per_address, "Clients served at once from one address");
  app.add_option("--timeout", timeout_s, "Seconds a client may stay silent");
  app.add_option("--request-timeout", request_timeout_s, "Seconds a client may take to send one request");
  app.add_option("--connection-timeout", connection_timeout_s, "Seconds a connection may last");
  app.add_option("--max-pack-mb", max_pack_mb, "Largest push accepted, in MiB of object bytes");
  add_quiet(app, quiet);
  return run_command(app, a, [&]() -> int {
    ::signal(SIGPIPE, SIG_IGN);
    vcs::DaemonOptions o;
    o.root = root;
    o.allow_push = allow_push;
    if (allow_push) {
      if (token_file.empty())
        throw vcs::Error(vcs::ErrorCode::BadInput, "--allow-push needs --token-file: pushes are accepted only with a token");
      o.token = read_token_file(token_file);
    }
    o.limits.max_bytes = max_pack_mb << 20;
    if (max_clients < 1 || max_per_address < 1 || timeout_s < 1 || request_timeout_s < 1 || connection_timeout_s < 1)
      throw vcs::Error(vcs::ErrorCode::BadInput, "the client limits and timeouts must be at least 1");
    o.request_timeout = std::chrono::seconds(request_timeout_s);
    o.connection_timeout = std::chrono::seconds(connection_timeout_s);
    auto colon = listen.rfind(':');
    if (colon == std::string::npos) throw vcs::Error(vcs::ErrorCode::BadInput, "--listen wants ADDR:PORT");
    std::string addr = listen.substr(0, colon);
    if (addr.size() > 2 && addr.front() == '[' && addr.back() == ']') addr = addr.substr(1, addr.size() - 2);
    int port = 0;
    try {
      port = std::stoi(listen.substr(colon + 1));
    } catch (...) {
      throw vcs::Error(vcs::ErrorCode::BadInput, "--listen: bad port in '" + listen + "'");
    }
    vcs::confine_to_root(root, ".");  // the root must exist
    int bound = 0;
    int lfd = vcs::listen_tcp(addr, port, bound);
    std::fprintf(stderr, "mvcs daemon: listening on %s:%d, root %s, %s\n", addr.c_str(), bound, root.c_str(),
                 allow_push ? "pushes with the token" : "read-only");
    std::fflush(stderr);
    vcs::DaemonSlots slots{size_t(max_clients), size_t(max_per_address)};
    auto reap = [&] {
      for (pid_t p; (p = ::waitpid(-1, nullptr, WNOHANG)) > 0;) slots.remove(p);
    };
    for (;;) {
      reap();
      sockaddr_storage peer{};
      socklen_t peer_len = sizeof peer;
      int fd = ::accept4(lfd, reinterpret_cast<sockaddr*>(&peer), &peer_len, SOCK_CLOEXEC);
      if (fd < 0) {
        if (errno == EINTR || errno == ECONNABORTED || errno == EMFILE || errno == ENFILE) continue;
        throw vcs::Error(vcs::ErrorCode::Io, "accept failed");
      }
      reap();
      char host[NI_MAXHOST] = "?";
      ::getnameinfo(reinterpret_cast<sockaddr*>(&peer), peer_len, host, sizeof host, nullptr, 0, NI_NUMERICHOST);
      if (auto why = slots.refusal(host)) {
        vcs::FdChannel c(fd, fd);
        try {
          vcs::write_error(c, *why);
        } catch (...) {
        }
        continue;
      }
      pid_t pid = ::fork();
      if (pid == 0) {
        ::close(lfd);
        handle_client(fd, o, timeout_s);
      }
      ::close(fd);
      if (pid > 0) slots.add(pid, host);
    }
  });
}

}  // namespace mvcs::commands
