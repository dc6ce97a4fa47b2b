#include "vcs/repo/Hooks.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <map>

#include "vcs/base/Error.h"
#include "vcs/repo/RepoTransaction.h"

extern char** environ;

namespace mvcs::vcs {

std::filesystem::path hook_path(const Repository& repo, std::string_view name) {
  return repo.dir() / "hooks" / std::string(name);
}

bool hook_present(const Repository& repo, std::string_view name) {
  std::filesystem::path p = hook_path(repo, name);
  struct stat st;
  return ::stat(p.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(p.c_str(), X_OK) == 0;
}

std::optional<int> run_hook(const Repository& repo, std::string_view name, const HookRun& run) {
  if (!hook_present(repo, name)) return std::nullopt;
  std::string file = hook_path(repo, name).string();
  std::map<std::string, std::string> env;
  for (char** e = environ; e && *e; ++e) {
    std::string_view kv(*e);
    size_t eq = kv.find('=');
    if (eq != std::string_view::npos) env[std::string(kv.substr(0, eq))] = std::string(kv.substr(eq + 1));
  }
  env["MVCS_DIR"] = repo.dir().string();
  env["MVCS_WORK_TREE"] = repo.work_tree().string();
  for (const auto& [k, v] : run.env) env[k] = v;
  std::vector<std::string> env_s, argv_s{file};
  for (const auto& [k, v] : env) env_s.push_back(k + "=" + v);
  argv_s.insert(argv_s.end(), run.args.begin(), run.args.end());
  std::vector<char*> argv, envp;
  for (auto& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  for (auto& e : env_s) envp.push_back(e.data());
  envp.push_back(nullptr);

  // Standard input: a socket pair, so that a hook that exits without reading cannot kill
  // us with SIGPIPE (send() with MSG_NOSIGNAL).
  int sv[2] = {-1, -1};
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  if (run.stdin_data.empty()) {
    posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  } else {
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sv) != 0) {
      posix_spawn_file_actions_destroy(&fa);
      throw Error(ErrorCode::Io, "cannot run hook " + std::string(name) + ": " + std::strerror(errno));
    }
    ::shutdown(sv[1], SHUT_WR);
    posix_spawn_file_actions_adddup2(&fa, sv[1], 0);
  }
  posix_spawn_file_actions_addchdir_np(&fa, repo.work_tree().c_str());
  pid_t pid = -1;
  int rc = posix_spawn(&pid, file.c_str(), &fa, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&fa);
  if (sv[1] >= 0) ::close(sv[1]);
  if (rc != 0) {
    if (sv[0] >= 0) ::close(sv[0]);
    throw Error(ErrorCode::Io, "cannot run hook " + file + ": " + std::strerror(rc));
  }
  if (sv[0] >= 0) {
    ::shutdown(sv[0], SHUT_RD);
    size_t off = 0;
    while (off < run.stdin_data.size()) {
      ssize_t n = ::send(sv[0], run.stdin_data.data() + off, run.stdin_data.size() - off, MSG_NOSIGNAL);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;  // the hook stopped reading: what it does next is its business
      off += size_t(n);
    }
    ::close(sv[0]);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error(ErrorCode::Io, "waiting for hook " + file + ": " + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  if (WIFSIGNALED(status)) return 128 + WTERMSIG(status);
  return 1;
}

void run_post_checkout(Repository& repo, const std::optional<objects::ObjectId>& previous,
                       const std::optional<objects::ObjectId>& now, bool branch_switch,
                       const std::vector<std::pair<std::string, std::string>>& env) {
  const std::string zeros(64, '0');
  HookRun run;
  run.args = {previous ? previous->hex() : zeros, now ? now->hex() : zeros, branch_switch ? "1" : "0"};
  run.env = env;
  run_hook(repo, "post-checkout", run);
}

std::optional<objects::ObjectId> head_commit(Repository& repo) {
  RepoTransaction t(repo, false);
  return t.refs.resolve(kHead);
}

}  // namespace mvcs::vcs
