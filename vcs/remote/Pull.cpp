#include "vcs/remote/Pull.h"

#include "vcs/base/Error.h"
#include "vcs/store/MergeState.h"
#include "vcs/remote/Remotes.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {
using objects::ObjectId;

MergeResult integrate_fetched_head(Repository& repo, const ObjectId& fetched, const std::string& what,
                                   const MergeOptions& merge_options, Progress* progress) {
  MergeOptions o = merge_options;
  o.reflog_action = "pull";
  return merge(repo, fetched, "remote-tracking branch '" + what + "'", o, progress);
}

PullResult pull(Repository& repo, const std::optional<std::string>& remote_in, const std::optional<std::string>& branch_in,
                const ConnectOptions& connect, const MergeOptions& merge_options, Progress* progress) {
  if (repo.bare()) throw Error(ErrorCode::Refused, "this operation must be run in a work tree");
  {
    RepoTransaction t(repo, false);
    refuse_during_merge(*t.txn, "pull");
  }
  PullResult r;
  CurrentBranch here = current_branch(repo);
  const std::optional<std::string>& current = here.branch;
  const std::optional<Upstream>& up = here.upstream;
  if (!remote_in && !up) {
    if (!current) throw Error(ErrorCode::Refused, "You are not currently on a branch.\n"
                                                  "Please specify which branch you want to merge with:\n\n"
                                                  "    mvcs pull <remote> <branch>");
    throw Error(ErrorCode::Refused,
                "There is no tracking information for the current branch.\n"
                "Please specify which branch you want to merge with:\n\n"
                "    mvcs pull <remote> <branch>\n\n"
                "If you wish to set tracking information for this branch you can do so with:\n\n"
                "    mvcs config branch." + *current + ".remote " + std::string(kDefaultRemote) + "\n"
                "    mvcs config branch." + *current + ".merge refs/heads/" + *current + "\n\n"
                "or by pushing it once with 'mvcs push -u " + std::string(kDefaultRemote) + " " + *current + "'.");
  }
  r.remote = remote_in ? *remote_in : up->remote;
  if (branch_in) r.merge_ref = branch_in->rfind("refs/", 0) == 0 ? *branch_in : std::string(kBranchPrefix) + *branch_in;
  else if (up && (!remote_in || *remote_in == up->remote)) r.merge_ref = up->merge_ref;
  else
    throw Error(ErrorCode::Refused, "You asked to pull from the remote '" + r.remote +
                                        "', but did not specify a branch. Because this is not the default\n"
                                        "configured remote for your current branch, you must specify a branch:\n\n"
                                        "    mvcs pull " + r.remote + " <branch>");
  r.fetched = fetch(repo, r.remote, connect, progress);
  auto id = r.fetched.remote.find(r.merge_ref);
  if (!id) throw Error(ErrorCode::NotFound, "couldn't find remote ref " + r.merge_ref);
  std::string what = r.remote + "/" + (r.merge_ref.rfind(kBranchPrefix, 0) == 0 ? r.merge_ref.substr(kBranchPrefix.size()) : r.merge_ref);
  r.integrated = integrate_fetched_head(repo, *id, what, merge_options, progress);
  return r;
}

}  // namespace mvcs::vcs
