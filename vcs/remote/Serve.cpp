#include "vcs/history/CommitWalk.h"
#include "vcs/remote/Serve.h"

#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"
#include "vcs/remote/Protocol.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

namespace {

void serve_fetch(Repository& repo, Channel& c, const Advertisement& adv, ServeResult& r) {
  std::vector<ObjectId> wants, haves;
  size_t lines = 0;
  while (auto line = read_text(c)) {
    if (++lines > (size_t(1) << 22)) throw Error(ErrorCode::Refused, "protocol error: too many wants and haves");
    auto id = line->size() == 69 ? ObjectId::from_hex(line->substr(5)) : std::nullopt;
    if (!id) throw Error(ErrorCode::Refused, "protocol error: bad negotiation line");
    if (line->rfind("want ", 0) == 0) wants.push_back(*id);
    else if (line->rfind("have ", 0) == 0) haves.push_back(*id);
    else throw Error(ErrorCode::Refused, "protocol error: bad negotiation line");
  }
  c.set_request_deadline(std::nullopt);
  // Only what the refs reach may be asked for: unreachable objects stay private.
  for (const auto& w : wants) {
    bool advertised = false;
    for (const auto& [n, id] : adv.refs) advertised |= id == w;
    if (!advertised) throw Error(ErrorCode::Refused, "not our ref: " + w.hex());
  }
  RepoTransaction t(repo, false);
  auto ids = objects_to_send(t.store, wants, haves);
  r.objects_sent = send_pack(t.store, ids, c).objects;
}

void serve_push(Repository& repo, Channel& c, const ServeOptions& o, ServeResult& r) {
  std::vector<RefUpdate> updates;
  while (auto line = read_text(c)) {
    if (updates.size() > 100000) throw Error(ErrorCode::Refused, "protocol error: too many ref updates");
    if (!o.allow_push) throw Error(ErrorCode::Refused, o.push_refusal);
    updates.push_back(parse_update(*line));
  }
  if (!o.allow_push) throw Error(ErrorCode::Refused, o.push_refusal);
  c.set_request_deadline(std::nullopt);
  ReceivedPack pack = receive_pack(c, o.limits);
  std::vector<ObjectId> tips;
  for (const auto& u : updates) tips.push_back(u.new_id);

  RepoTransaction t(repo, true);
  check_and_store_pack(t, repo.settings(), pack, tips);
  auto head_branch = t.refs.head_branch();
  for (const auto& u : updates) {
    std::string name = short_ref_name(u.name);
    auto current = t.refs.resolve(u.name);
    if (current != u.old_id)
      throw Error(ErrorCode::RefConflict, "! [rejected] " + name + " (" + u.name + " moved meanwhile: it is " +
                                              (current ? current->short_hex(7) : std::string("absent")) +
                                              ", not the " + (u.old_id ? u.old_id->short_hex(7) : std::string("absence")) +
                                              " the push expected; fetch first)");
    auto type = t.store.type_of(u.new_id);
    bool branch = u.name.rfind(kBranchPrefix, 0) == 0;
    if (branch ? type != ObjectType::Commit : (type != ObjectType::Commit && type != ObjectType::Tag))
      throw Error(ErrorCode::Refused, "! [rejected] " + name + " (it would point to a " +
                                          std::string(type ? type_name(*type) : "missing object") + ")");
    if (branch && !repo.bare() && head_branch == u.name)
      throw Error(ErrorCode::Refused, "! [remote rejected] " + name +
                                          " (refusing to update the checked-out branch " + u.name +
                                          " of a non-bare repository; push to a bare repository or another branch)");
    if (current && !u.force) {
      if (!branch)
        throw Error(ErrorCode::Refused, "! [rejected] " + name + " (tag already exists; use --force to replace it)");
      if (!reaches(t.store, u.new_id, *current))
        throw Error(ErrorCode::Refused, "! [rejected] " + name + " (non-fast-forward)");
    }
    t.refs.update(u.name, u.new_id, current);
  }
  t.commit();
  r.pushed = true;
  r.objects_received = pack.objects.size();
  write_text(c, "ok");
  write_flush(c);
}

}  // namespace

Advertisement advertise(Repository& repo, bool push_allowed) {
  RepoTransaction t(repo, false);
  Advertisement a;
  a.bare = repo.bare();
  a.push_allowed = push_allowed;
  a.head = t.refs.head_branch();
  for (std::string_view prefix : {kBranchPrefix, kTagPrefix})
    for (auto& [name, id] : t.refs.list(prefix))
      if (shareable_ref(name)) a.refs.emplace_back(name, id);
  return a;
}

ServeResult serve(Repository& repo, Channel& c, const ServeOptions& o) {
  ServeResult r;
  try {
    Advertisement adv = advertise(repo, o.allow_push);
    write_advertisement(c, adv);
    std::optional<std::string> command;
    if (o.request_timeout) c.set_request_deadline(Channel::Clock::now() + *o.request_timeout);
    try {
      command = read_text(c);
    } catch (const Error&) {
      return r;  // the client only wanted the refs and hung up
    }
    if (!command) return r;
    if (*command == "fetch") serve_fetch(repo, c, adv, r);
    else if (*command == "push") serve_push(repo, c, o, r);
    else throw Error(ErrorCode::Refused, "protocol error: unknown command '" + command->substr(0, 40) + "'");
  } catch (const std::exception& e) {
    try {
      write_error(c, e.what());
    } catch (...) {
    }
    throw;
  }
  return r;
}

}  // namespace mvcs::vcs
