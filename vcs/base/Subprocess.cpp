#include "vcs/base/Subprocess.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

#include "vcs/base/Error.h"

extern char** environ;

namespace mvcs::vcs {
namespace {

std::vector<std::string> child_environment(const std::vector<std::pair<std::string, std::string>>& extra) {
  std::map<std::string, std::string> env;
  for (char** e = environ; e && *e; ++e) {
    std::string_view kv(*e);
    size_t eq = kv.find('=');
    if (eq != std::string_view::npos) env[std::string(kv.substr(0, eq))] = std::string(kv.substr(eq + 1));
  }
  for (const auto& [k, v] : extra) env[k] = v;
  std::vector<std::string> out;
  for (const auto& [k, v] : env) out.push_back(k + "=" + v);
  return out;
}

std::vector<char*> c_strings(std::vector<std::string>& strings) {
  std::vector<char*> out;
  for (auto& s : strings) out.push_back(s.data());
  out.push_back(nullptr);
  return out;
}

// One direction of a socket pair: ends[0] is ours, ends[1] the child's.
void make_pipe(int ends[2], bool child_reads, const std::string& what) {
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    throw Error(ErrorCode::Io, "cannot run " + what + ": " + std::strerror(errno));
  ::shutdown(ends[0], child_reads ? SHUT_RD : SHUT_WR);
  ::shutdown(ends[1], child_reads ? SHUT_WR : SHUT_RD);
}

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

}  // namespace

Subprocess::Subprocess(const SpawnOptions& o) : what_(o.what.empty() && !o.argv.empty() ? o.argv[0] : o.what) {
  if (o.argv.empty()) throw Error(ErrorCode::Io, "cannot run a program without a name");
  std::vector<std::string> argv_s = o.argv, env_s = child_environment(o.env);
  std::vector<char*> argv = c_strings(argv_s), envp = c_strings(env_s);
  int in[2] = {-1, -1}, out[2] = {-1, -1};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  int rc = 0;
  try {
    if (o.in == ChildStream::Pipe) {
      make_pipe(in, true, what_);
      posix_spawn_file_actions_adddup2(&fa, in[1], 0);
    } else if (o.in == ChildStream::Null) {
      posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
    }
    if (o.out == ChildStream::Pipe) {
      make_pipe(out, false, what_);
      posix_spawn_file_actions_adddup2(&fa, out[1], 1);
    } else if (o.out == ChildStream::Null) {
      posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
    }
    if (!o.cwd.empty()) posix_spawn_file_actions_addchdir_np(&fa, o.cwd.c_str());
    rc = posix_spawnp(&pid_, argv[0], &fa, nullptr, argv.data(), envp.data());
  } catch (...) {
    posix_spawn_file_actions_destroy(&fa);
    for (int* fd : {&in[0], &in[1], &out[0], &out[1]}) close_fd(*fd);
    throw;
  }
  posix_spawn_file_actions_destroy(&fa);
  close_fd(in[1]);
  close_fd(out[1]);
  if (rc != 0) {
    close_fd(in[0]);
    close_fd(out[0]);
    pid_ = -1;
    throw Error(ErrorCode::Io, "cannot run " + what_ + ": " + std::strerror(rc));
  }
  in_ = in[0];
  out_ = out[0];
}

Subprocess::Subprocess(Subprocess&& other) noexcept
    : what_(std::move(other.what_)), pid_(other.pid_), in_(other.in_), out_(other.out_), status_(other.status_) {
  other.pid_ = -1;
  other.in_ = other.out_ = -1;
}

Subprocess::~Subprocess() {
  try {
    wait();
  } catch (...) {
    // Only a failing waitpid gets here; the child is then not ours to reap.
  }
}

int Subprocess::take_stdin() { return std::exchange(in_, -1); }
int Subprocess::take_stdout() { return std::exchange(out_, -1); }

bool Subprocess::feed_stdin(std::string_view bytes) {
  bool all = true;
  while (in_ >= 0 && !bytes.empty()) {
    ssize_t n = ::send(in_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      all = false;
      break;
    }
    bytes.remove_prefix(size_t(n));
  }
  close_fd(in_);
  return all && bytes.empty();
}

int Subprocess::wait() {
  close_fd(in_);
  close_fd(out_);
  if (pid_ < 0) return status_;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0)
    if (errno != EINTR) throw Error(ErrorCode::Io, "waiting for " + what_ + ": " + std::strerror(errno));
  pid_ = -1;
  status_ = WIFEXITED(status) ? WEXITSTATUS(status) : WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
  return status_;
}

}  // namespace mvcs::vcs
