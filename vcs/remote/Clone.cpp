#include "vcs/remote/Clone.h"

#include "vcs/ops/Checkout.h"
#include "vcs/base/Error.h"
#include "vcs/remote/Remotes.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

std::string default_clone_dir(const std::string& url) {
  RemoteUrl u = parse_remote_url(url);
  std::string p = u.path;
  while (!p.empty() && p.back() == '/') p.pop_back();
  auto slash = p.find_last_of("/:");
  std::string name = slash == p.npos ? p : p.substr(slash + 1);
  if (name.size() > 5 && name.substr(name.size() - 5) == ".mvcs") name.resize(name.size() - 5);
  if (name.empty() || name == "." || name == ".." || name == "~")
    throw Error(ErrorCode::BadInput, "cannot tell a directory name from '" + url + "'; give one");
  return name;
}

CloneResult clone(const std::string& url, const fs::path& dir, bool bare, const ConnectOptions& connect,
                  Progress* progress, const std::optional<objects::Signature>& mover) {
  parse_remote_url(url);  // refusals before anything is made
  std::error_code ec;
  bool existed = fs::exists(dir, ec);
  if (existed && (!fs::is_directory(dir, ec) || !fs::is_empty(dir, ec)))
    throw Error(ErrorCode::AlreadyExists, "destination path '" + dir.string() + "' already exists and is not an empty directory");
  CloneResult r;
  try {
    Repository repo = bare ? Repository::init_bare(dir) : Repository::init(dir);
    r.dir = bare ? repo.dir() : repo.work_tree();
    if (mover && !bare) repo.set_ref_mover(*mover);
    Remote remote = add_remote(repo, std::string(kDefaultRemote), absolute_local_url(url));
    FetchSpec spec;
    spec.src_prefix = remote.src_prefix;
    spec.dst_prefix = bare ? std::string(kBranchPrefix) : remote.dst_prefix;
    spec.limits = connect.limits;
    ConnectOptions o = connect;
    o.self_dir = repo.dir().string();
    {
      auto conn = Connection::open(url, o);
      r.fetched = fetch_over(repo, conn->channel(), spec, progress);
    }
    std::string head = r.fetched.remote.head.value_or(std::string(kBranchPrefix) + "main");
    if (!r.fetched.remote.find(head) && !r.fetched.remote.refs.empty())
      for (const auto& [name, id] : r.fetched.remote.refs)
        if (name.rfind(kBranchPrefix, 0) == 0) {
          head = name;
          break;
        }
    std::string branch = head.substr(kBranchPrefix.size());
    {
      RepoTransaction t(repo, true);
      t.refs.set_symbolic(kHead, head);
      t.commit();
    }
    if (!bare) {
      set_upstream(repo, branch, {std::string(kDefaultRemote), head});
      if (auto id = r.fetched.remote.find(head)) {
        SwitchResult s = switch_to(repo, branch, false, true, remote.dst_prefix + branch, progress, "clone: from " + url);
        r.files_written = s.files_written;
        r.branch = branch;
      }
    }
  } catch (...) {
    if (!existed) fs::remove_all(dir, ec);
    else
      for (const auto& e : fs::directory_iterator(dir, ec)) fs::remove_all(e.path(), ec);
    throw;
  }
  return r;
}

}  // namespace mvcs::vcs
