// Named remotes and upstream branches, kept in the repository's config as git keeps them:
//   remote.NAME.url   = URL
//   remote.NAME.fetch = +refs/heads/*:refs/remotes/NAME/*
//   branch.BRANCH.remote = NAME, branch.BRANCH.merge = refs/heads/OTHER
// Config keys are case-insensitive, so are remote names. Remote names are letters,
// digits, '-' and '_'.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

// The remote a clone names, and fetch and push use when none is named and the current
// branch has no upstream.
inline constexpr std::string_view kDefaultRemote = "origin";

struct Remote {
  std::string name, url;
  // The fetch refspec "+SRC*:DST*": remote refs under src_prefix land under dst_prefix.
  std::string src_prefix = "refs/heads/", dst_prefix;
  bool force = true;
};

std::vector<Remote> list_remotes(Repository& repo);
// Raises Error(BadInput) for a refspec other than the "+A/*:B/*" form.
std::optional<Remote> find_remote(Repository& repo, const std::string& name);
// Checks the name and the URL (parse_remote_url) and saves the config.
// Raises Error(AlreadyExists), Error(BadInput), Error(Refused).
Remote add_remote(Repository& repo, const std::string& name, const std::string& url);
// Drops the remote's config, the upstream settings that name it, and (in one
// transaction) its tracking refs. Raises Error(NotFound).
void remove_remote(Repository& repo, const std::string& name);

struct Upstream {
  std::string remote;     // a remote name
  std::string merge_ref;  // refs/heads/NAME on the remote
};
std::optional<Upstream> upstream_of(Repository& repo, const std::string& branch);
void set_upstream(Repository& repo, const std::string& branch, const Upstream& upstream);

// HEAD's branch name and its upstream, if any (for the defaults of fetch, push and pull).
struct CurrentBranch {
  std::optional<std::string> branch;  // nullopt: HEAD is detached
  std::optional<Upstream> upstream;
};
CurrentBranch current_branch(Repository& repo);

// What `fetch` and `push` talk to when no remote is named: the current branch's
// upstream's remote, else kDefaultRemote.
std::string default_remote(Repository& repo);

// A remote name or a URL, as the transfer commands take it: a configured remote's URL
// and refspec, or the URL itself (`remote` empty). Raises Error(NotFound) for a word
// that is neither a configured remote nor looks like a URL or path.
struct RemoteTarget {
  std::optional<Remote> remote;
  std::string url;
};
RemoteTarget resolve_remote(Repository& repo, const std::string& remote_or_url);

// Tracking refs (refs/remotes/REMOTE/BRANCH) as "REMOTE/BRANCH" and their commits.
std::vector<std::pair<std::string, objects::ObjectId>> list_remote_branches(Repository& repo);

}  // namespace mvcs::vcs
