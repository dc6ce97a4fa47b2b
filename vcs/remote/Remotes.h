// Named remotes and upstream branches, kept in the repository's config as git keeps them:
//   remote.NAME.url   = URL
//   remote.NAME.fetch = +refs/heads/*:refs/remotes/NAME/*
//   branch.BRANCH.remote = NAME, branch.BRANCH.merge = refs/heads/OTHER
// Config keys are case-insensitive, so are remote names. Remote names are letters,
// digits, '-' and '_'.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {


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

// Tracking refs (refs/remotes/REMOTE/BRANCH) as "REMOTE/BRANCH" and their commits.
std::vector<std::pair<std::string, objects::ObjectId>> list_remote_branches(Repository& repo);

}  // namespace mvcs::vcs
