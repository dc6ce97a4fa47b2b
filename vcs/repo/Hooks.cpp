#include "vcs/repo/Hooks.h"

#include <sys/stat.h>
#include <unistd.h>

#include "vcs/base/Subprocess.h"
#include "vcs/repo/RepoTransaction.h"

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
  SpawnOptions o;
  o.argv = {file};
  o.argv.insert(o.argv.end(), run.args.begin(), run.args.end());
  o.env = {{"MVCS_DIR", repo.dir().string()}, {"MVCS_WORK_TREE", repo.work_tree().string()}};
  o.env.insert(o.env.end(), run.env.begin(), run.env.end());
  o.cwd = repo.work_tree();
  o.in = run.stdin_data.empty() ? ChildStream::Null : ChildStream::Pipe;
  o.what = "hook " + file;
  Subprocess hook(o);
  hook.feed_stdin(run.stdin_data);
  return hook.wait();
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
