#include "vcs/history/CommitWalk.h"
#include "vcs/remote/Fetch.h"

#include <set>

#include "vcs/base/Error.h"
#include "vcs/remote/Remotes.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {
using objects::ObjectId;

FetchResult fetch_over(Repository& repo, Channel& c, const FetchSpec& spec, Progress* progress) {
  FetchResult r;
  r.remote = read_advertisement(c);

  // Which remote refs land where.
  std::vector<std::pair<std::string, std::string>> mapping;  // remote ref, local ref
  for (const auto& [name, id] : r.remote.refs) {
    if (!spec.dst_prefix.empty() && name.rfind(spec.src_prefix, 0) == 0)
      mapping.emplace_back(name, spec.dst_prefix + name.substr(spec.src_prefix.size()));
    else if (spec.tags && name.rfind(kTagPrefix, 0) == 0)
      mapping.emplace_back(name, name);
  }

  std::vector<ObjectId> wants, haves;
  {
    RepoTransaction t(repo, false);
    std::set<ObjectId> asked;
    // Without tracking refs every tip is wanted (pull URL BRANCH needs them all).
    for (const auto& [name, id] : r.remote.refs) {
      bool mapped = spec.dst_prefix.empty();
      for (const auto& m : mapping) mapped |= m.first == name;
      if (mapped && !t.store.has(id) && asked.insert(id).second) wants.push_back(id);
    }
    std::set<ObjectId> seen;
    for (const auto& [name, id] : t.refs.list("refs/"))
      if (seen.insert(id).second) haves.push_back(id);
    if (auto h = t.refs.resolve(kHead); h && seen.insert(*h).second) haves.push_back(*h);
  }

  ReceivedPack pack;
  if (!wants.empty()) {
    write_text(c, "fetch");
    for (const auto& w : wants) write_text(c, "want " + w.hex());
    for (const auto& h : haves) write_text(c, "have " + h.hex());
    write_flush(c);
    pack = receive_pack(c, spec.limits, progress);
  }
  c.close_write();
  r.pack = pack.stats;

  RepoTransaction t(repo, true);
  std::vector<ObjectId> tips;
  for (const auto& [remote_ref, local_ref] : mapping) tips.push_back(*r.remote.find(remote_ref));
  r.keyframes = check_and_store_pack(t, repo.settings(), pack, tips, progress).keyframes;
  auto head_branch = t.refs.head_branch();
  for (const auto& [remote_ref, local_ref] : mapping) {
    ObjectId id = *r.remote.find(remote_ref);
    auto old = t.refs.resolve(local_ref);
    if (old == id) continue;
    bool tag = local_ref.rfind(kTagPrefix, 0) == 0;
    if (tag && old) continue;  // existing tags are never moved by a fetch
    if (!tag && !repo.bare() && head_branch == local_ref)
      throw Error(ErrorCode::Refused, "refusing to fetch into the checked-out branch " + local_ref);
    RefChange ch{remote_ref, local_ref, old, id, false};
    if (old && !reaches(t.store, id, *old)) ch.forced = true;
    t.refs.update(local_ref, id, old, !old ? "fetch: storing head" : ch.forced ? "fetch: forced-update" : "fetch: fast-forward");
    r.updated.push_back(ch);
  }
  t.commit();
  r.bytes_in = c.bytes_read();
  r.bytes_out = c.bytes_written();
  return r;
}

FetchResult fetch(Repository& repo, const std::string& remote_or_url, const ConnectOptions& connect,
                  Progress* progress) {
  FetchSpec spec;
  RemoteTarget target = resolve_remote(repo, remote_or_url);
  if (target.remote) {
    spec.src_prefix = target.remote->src_prefix;
    spec.dst_prefix = target.remote->dst_prefix;
  }
  spec.limits = connect.limits;
  ConnectOptions o = connect;
  o.self_dir = repo.dir().string();
  auto conn = Connection::open(target.url, o);
  FetchResult r = fetch_over(repo, conn->channel(), spec, progress);
  r.url = target.url;
  return r;
}

}  // namespace mvcs::vcs
