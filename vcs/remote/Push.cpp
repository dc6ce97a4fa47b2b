#include "vcs/remote/Push.h"

#include <set>

#include "vcs/base/Error.h"
#include "vcs/history/CommitWalk.h"
#include "vcs/remote/Protocol.h"
#include "vcs/remote/Remotes.h"
#include "vcs/repo/Hooks.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {
using objects::ObjectId;

std::optional<PushSpec> push_spec(const std::string& arg, const std::optional<std::string>& current, bool tags,
                                  bool force) {
  std::string local = arg, dst = arg;
  if (auto colon = arg.find(':'); colon != std::string::npos) {
    local = arg.substr(0, colon);
    dst = arg.substr(colon + 1);
  }
  if (local.empty()) {
    if (!current && !tags) throw Error(ErrorCode::Refused, "You are not currently on a branch; name the branch to push.");
    if (!current) return std::nullopt;
    local = dst = *current;
  }
  auto full = [](const std::string& n) { return n.rfind("refs/", 0) == 0 ? n : std::string(kBranchPrefix) + n; };
  return PushSpec{full(local), full(dst), force};
}

namespace {

// githooks(5): "<local ref> <local sha> <remote ref> <remote sha>" per update, zeros for
// a ref the remote does not have.
void run_pre_push(Repository& repo, const PrePush& who, const std::vector<PushedRef>& refs) {
  if (!hook_present(repo, "pre-push")) return;
  const std::string zeros(2 * ObjectId::kSize, '0');
  HookRun run;
  run.args = {who.name, who.url};
  for (const PushedRef& p : refs) {
    if (p.up_to_date) continue;
    run.stdin_data += p.local_ref + " " + p.new_id.hex() + " " + p.remote_ref + " " +
                      (p.old_id ? p.old_id->hex() : zeros) + "\n";
  }
  auto status = run_hook(repo, "pre-push", run);
  if (status && *status != 0)
    throw Error(ErrorCode::HookFailed, "the pre-push hook failed (exit " + std::to_string(*status) +
                                           "); nothing was pushed (use --no-verify to skip it)");
}

}  // namespace

PushResult push_over(Repository& repo, Channel& c, const std::vector<PushSpec>& specs_in, bool tags, bool force_tags,
                     Progress* progress, const PrePush* pre_push) {
  PushResult r;
  Advertisement adv = read_advertisement(c);
  RepoTransaction t(repo, false);
  std::vector<PushSpec> specs = specs_in;
  if (tags)
    for (const auto& [name, id] : t.refs.list(kTagPrefix)) specs.push_back({name, name, force_tags});

  std::vector<RefUpdate> updates;
  std::vector<ObjectId> news;
  std::set<std::string> seen_remote;
  for (const auto& s : specs) {
    if (!shareable_ref(s.remote_ref)) throw Error(ErrorCode::BadInput, "cannot push to '" + s.remote_ref + "'");
    if (!seen_remote.insert(s.remote_ref).second) continue;
    auto id = t.refs.resolve(s.local_ref);
    if (!id) throw Error(ErrorCode::NotFound, "src refspec " + short_ref_name(s.local_ref) + " does not match any");
    PushedRef p{s.local_ref, s.remote_ref, adv.find(s.remote_ref), *id, false, false};
    std::string label = short_ref_name(s.local_ref) + " -> " + short_ref_name(s.remote_ref);
    if (p.old_id == p.new_id) {
      p.up_to_date = true;
      r.refs.push_back(p);
      continue;
    }
    bool branch = s.remote_ref.rfind(kBranchPrefix, 0) == 0;
    if (p.old_id) {
      bool ff = branch && t.store.has(*p.old_id) && reaches(t.store, *id, *p.old_id);
      if (!ff) {
        if (!s.force) {
          if (!branch)
            throw Error(ErrorCode::Refused, "! [rejected] " + label + " (already exists)\n"
                                            "hint: Updates were rejected because the tag already exists in the remote.");
          if (!t.store.has(*p.old_id))
            throw Error(ErrorCode::Refused,
                        "! [rejected] " + label + " (fetch first)\n"
                        "hint: Updates were rejected because the remote contains work that you do not\n"
                        "hint: have locally. Integrate the remote changes (e.g. 'mvcs pull ...')\n"
                        "hint: before pushing again.");
          throw Error(ErrorCode::Refused,
                      "! [rejected] " + label + " (non-fast-forward)\n"
                      "hint: Updates were rejected because the tip of your current branch is behind\n"
                      "hint: its remote counterpart. Integrate the remote changes (e.g. 'mvcs pull ...')\n"
                      "hint: before pushing again, or use --force to overwrite them.");
        }
        p.forced = true;
      }
    }
    updates.push_back({s.remote_ref, p.old_id, *id, p.forced});
    news.push_back(*id);
    r.refs.push_back(p);
  }
  if (updates.empty()) {
    c.close_write();
    return r;
  }
  if (!adv.push_allowed)
    throw Error(ErrorCode::Refused, "the remote does not accept pushes (a read-only daemon, or no valid push "
                                    "token: set MVCS_TOKEN or use --token-file)");
  if (pre_push) {
    try {
      run_pre_push(repo, *pre_push, r.refs);
    } catch (const Error&) {
      c.close_write();
      throw;
    }
  }
  std::vector<ObjectId> haves;
  for (const auto& [name, id] : adv.refs)
    if (t.store.has(id)) haves.push_back(id);
  auto ids = objects_to_send(t.store, news, haves);

  try {
    write_text(c, "push");
    for (const auto& u : updates) write_text(c, format_update(u));
    write_flush(c);
    r.pack = send_pack(t.store, ids, c, progress);
  } catch (const Error& e) {
    if (e.code() != ErrorCode::Io) throw;
    // The server stopped reading: its reason is waiting in an 'E' frame.
    read_frame(c);
    throw;
  }
  auto reply = read_text(c);
  if (!reply || *reply != "ok") throw Error(ErrorCode::Refused, "protocol error: the remote did not confirm the push");
  c.close_write();
  r.bytes_in = c.bytes_read();
  r.bytes_out = c.bytes_written();
  return r;
}

PushResult push(Repository& repo, const std::string& remote_or_url, const std::vector<PushSpec>& specs, bool tags,
                const ConnectOptions& connect, Progress* progress, bool verify) {
  RemoteTarget target = resolve_remote(repo, remote_or_url);
  const PrePush who{target.remote ? target.remote->name : target.url, target.url};
  const std::optional<Remote>& remote = target.remote;
  ConnectOptions o = connect;
  o.self_dir = repo.dir().string();
  PushResult r;
  {
    auto conn = Connection::open(target.url, o);
    r = push_over(repo, conn->channel(), specs, tags, false, progress, verify ? &who : nullptr);
  }
  r.url = target.url;
  if (remote) {
    RepoTransaction t(repo, true);
    for (const auto& p : r.refs) {
      if (p.remote_ref.rfind(remote->src_prefix, 0) != 0) continue;
      std::string tracking = remote->dst_prefix + p.remote_ref.substr(remote->src_prefix.size());
      auto old = t.refs.resolve(tracking);
      if (old != p.new_id) t.refs.update(tracking, p.new_id, old, "update by push");
    }
    t.commit();
  }
  return r;
}

}  // namespace mvcs::vcs
