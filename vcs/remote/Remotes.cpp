#include "vcs/remote/Remotes.h"

#include "vcs/base/Error.h"
#include "vcs/remote/RemoteUrl.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {

namespace {

bool valid_remote_name(const std::string& n) {
  if (n.empty() || n.size() > 100 || n.front() == '-') return false;
  for (char c : n)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_')) return false;
  return true;
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

std::optional<Remote> find_remote(Repository& repo, const std::string& name_in) {
  std::string name = lower(name_in);
  if (!valid_remote_name(name)) return std::nullopt;
  const Config& c = repo.config();
  auto url = c.get("remote." + name + ".url");
  if (!url) return std::nullopt;
  Remote r;
  r.name = name;
  r.url = *url;
  r.dst_prefix = std::string(kRemotePrefix) + name + "/";
  if (auto spec = c.get("remote." + name + ".fetch")) {
    std::string s = *spec;
    r.force = !s.empty() && s.front() == '+';
    if (r.force) s.erase(0, 1);
    auto colon = s.find(':');
    if (colon == s.npos || colon < 1 || s[colon - 1] != '*' || s.back() != '*')
      throw Error(ErrorCode::BadInput, "remote." + name + ".fetch: only refspecs of the form +refs/heads/*:refs/remotes/" +
                                           name + "/* are supported, not '" + *spec + "'");
    r.src_prefix = s.substr(0, colon - 1);
    r.dst_prefix = s.substr(colon + 1, s.size() - colon - 2);
    auto ok = [](const std::string& p) { return p.rfind("refs/", 0) == 0 && p.back() == '/' && p.find("..") == p.npos; };
    if (!ok(r.src_prefix) || !ok(r.dst_prefix))
      throw Error(ErrorCode::BadInput, "remote." + name + ".fetch: bad refspec '" + *spec + "'");
  }
  return r;
}

std::vector<Remote> list_remotes(Repository& repo) {
  std::vector<Remote> out;
  for (const auto& [key, value] : repo.config().entries()) {
    if (key.rfind("remote.", 0) != 0 || key.size() < 11 || key.substr(key.size() - 4) != ".url") continue;
    if (auto r = find_remote(repo, key.substr(7, key.size() - 11))) out.push_back(*r);
  }
  return out;
}

Remote add_remote(Repository& repo, const std::string& name_in, const std::string& url) {
  std::string name = lower(name_in);
  if (!valid_remote_name(name))
    throw Error(ErrorCode::BadInput, "'" + name_in + "' is not a valid remote name (letters, digits, '-' and '_')");
  if (find_remote(repo, name)) throw Error(ErrorCode::AlreadyExists, "remote " + name + " already exists");
  parse_remote_url(url);
  repo.config().set("remote." + name + ".url", url);
  repo.config().set("remote." + name + ".fetch", "+refs/heads/*:refs/remotes/" + name + "/*");
  repo.config().save();
  return *find_remote(repo, name);
}

void remove_remote(Repository& repo, const std::string& name_in) {
  auto r = find_remote(repo, name_in);
  if (!r) throw Error(ErrorCode::NotFound, "no such remote: '" + name_in + "'");
  {
    RepoTransaction t(repo, true);
    for (const auto& [ref, id] : t.refs.list(r->dst_prefix)) t.refs.remove(ref, id);
    t.commit();
  }
  Config& c = repo.config();
  std::vector<std::string> doomed;
  for (const auto& [key, value] : c.entries()) {
    if (key.rfind("remote." + r->name + ".", 0) == 0) doomed.push_back(key);
    if (key.rfind("branch.", 0) == 0 && key.size() > 7 + 7 && key.substr(key.size() - 7) == ".remote" &&
        lower(value) == r->name) {
      std::string b = key.substr(0, key.size() - 7);
      doomed.push_back(key);
      doomed.push_back(b + ".merge");
    }
  }
  for (const auto& k : doomed) c.unset(k);
  c.save();
}

std::optional<Upstream> upstream_of(Repository& repo, const std::string& branch) {
  const Config& c = repo.config();
  auto remote = c.get("branch." + branch + ".remote");
  auto merge = c.get("branch." + branch + ".merge");
  if (!remote || !merge) return std::nullopt;
  return Upstream{*remote, *merge};
}

void set_upstream(Repository& repo, const std::string& branch, const Upstream& u) {
  repo.config().set("branch." + branch + ".remote", u.remote);
  repo.config().set("branch." + branch + ".merge", u.merge_ref);
  repo.config().save();
}

std::vector<std::pair<std::string, objects::ObjectId>> list_remote_branches(Repository& repo) {
  RepoTransaction t(repo, false);
  std::vector<std::pair<std::string, objects::ObjectId>> out;
  for (auto& [ref, id] : t.refs.list(kRemotePrefix)) out.emplace_back(ref.substr(kRemotePrefix.size()), id);
  return out;
}

CurrentBranch current_branch(Repository& repo) {
  CurrentBranch c;
  {
    RepoTransaction t(repo, false);
    c.branch = t.refs.head_branch_name();
  }
  if (c.branch) c.upstream = upstream_of(repo, *c.branch);
  return c;
}

std::string default_remote(Repository& repo) {
  CurrentBranch c = current_branch(repo);
  return c.upstream ? c.upstream->remote : std::string(kDefaultRemote);
}

RemoteTarget resolve_remote(Repository& repo, const std::string& remote_or_url) {
  RemoteTarget t;
  t.remote = find_remote(repo, remote_or_url);
  if (t.remote) t.url = t.remote->url;
  else if (remote_or_url.find_first_of("/:.") == std::string::npos)
    throw Error(ErrorCode::NotFound, "'" + remote_or_url + "' does not appear to be an mvcs repository or a remote");
  else t.url = remote_or_url;
  return t;
}

}  // namespace mvcs::vcs
