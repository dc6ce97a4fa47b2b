// Repository hooks: executables in .mvcs/hooks/ named as git names them, run with git's
// arguments, standard input and meaning (githooks(5)).
//
//   pre-commit         no arguments; non-zero aborts the commit (skipped by --no-verify)
//   commit-msg         the message file's path; may edit it; non-zero aborts (--no-verify)
//   post-commit        no arguments; its status is ignored
//   post-checkout      previous HEAD id, new HEAD id, 1 for a branch switch / 0 for paths
//   pre-merge-commit   no arguments; non-zero aborts the merge commit
//   post-merge         1 if the merge was a squash, else 0; status ignored
//   pre-push           remote name, remote location; stdin lines
//                      "<local ref> <local id> <remote ref> <remote id>"; non-zero aborts
//
// A hook runs with the work tree as its current directory, the caller's environment plus
// MVCS_DIR (the .mvcs directory), MVCS_WORK_TREE and whatever HookRun::env adds, its
// standard output and error going where the caller's go. It is spawned directly
// (vcs/base/Subprocess.h, no shell): arguments reach it as they are. A hook file that is not
// executable is not run (as git). Hooks are local configuration: nothing a clone or fetch
// receives ever creates or changes one (they live outside the object store).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct HookRun {
  std::vector<std::string> args;
  std::string stdin_data;  // fed on standard input (then closed); empty: /dev/null
  std::vector<std::pair<std::string, std::string>> env;  // set or replaced for the hook
};

std::filesystem::path hook_path(const Repository& repo, std::string_view name);

// Whether `name` is installed: a regular file, executable by us.
bool hook_present(const Repository& repo, std::string_view name);

// Runs hook `name` and waits for it. Returns nullopt when it is not installed, else its
// exit status (128 + N when killed by signal N). Raises Error(Io) when it cannot be
// started. Never throws for what the hook itself does.
std::optional<int> run_hook(const Repository& repo, std::string_view name, const HookRun& run = {});

// post-checkout with git's arguments: the previous and new HEAD ids (64 zeros for none)
// and 1 for a branch switch or 0 for a checkout of paths. Its status is ignored, as git.
void run_post_checkout(Repository& repo, const std::optional<objects::ObjectId>& previous,
                       const std::optional<objects::ObjectId>& now, bool branch_switch,
                       const std::vector<std::pair<std::string, std::string>>& env = {});

// HEAD's commit now (nullopt: unborn), for callers that pass it to a hook.
std::optional<objects::ObjectId> head_commit(Repository& repo);

}  // namespace mvcs::vcs
