#include "vcs/ops/CherryPick.h"

#include "vcs/base/Error.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/store/MergeState.h"

namespace mvcs::vcs {
namespace {

PickResult pick_one(Repository& repo, const objects::ObjectId& id, const MergeOptions& o, Progress* progress) {
  PickResult p;
  p.picked = id;
  MergeResult r;
  MergeState state;
  {
    RepoTransaction t(repo, false);
    refuse_during_merge(*t.txn, "cherry-pick");
    std::optional<objects::ObjectId> head = t.refs.resolve(kHead);
    if (!head) throw Error(ErrorCode::BadRevision, "HEAD does not point to a commit yet (nothing to pick onto)");
    objects::Commit c = t.store.commit(id);
    if (c.parents.size() > 1)
      throw Error(ErrorCode::Refused, "commit " + id.short_hex(7) + " is a merge; cherry-pick takes single-parent commits");
    p.subject = c.message.substr(0, c.message.find('\n'));
    r.old_head = head;
    r.theirs = id;
    r.branch = t.refs.head_branch_name();
    if (!c.parents.empty()) r.base = c.parents[0];
    state.theirs = id;
    state.orig_head = *head;
    state.base = r.base;
    state.label = "commit '" + id.short_hex(7) + "'";
    state.message = c.message;
    state.pick = true;
  }
  MergeOptions mo = o;
  mo.message.reset();  // the picked commit's own message
  p.merged = merge_three_way(repo, std::move(r), std::move(state), mo, progress);
  return p;
}

}  // namespace

CherryPickResult cherry_pick(Repository& repo, const std::vector<std::string>& revs, const MergeOptions& o,
                             Progress* progress) {
  if (repo.bare()) throw Error(ErrorCode::Refused, "this operation must be run in a work tree");
  if (revs.empty()) throw Error(ErrorCode::BadInput, "nothing to cherry-pick: name one or more commits");
  std::vector<objects::ObjectId> ids;
  {
    RepoTransaction t(repo, false);
    for (const std::string& rev : revs) ids.push_back(resolve_commit(t.store, t.refs, rev));
  }
  CherryPickResult out;
  for (size_t i = 0; i < ids.size(); ++i) {
    out.picks.push_back(pick_one(repo, ids[i], o, progress));
    if (out.picks.back().merged.kind != MergeResult::Kind::Merged) {
      out.remaining.assign(ids.begin() + i + 1, ids.end());
      break;
    }
  }
  return out;
}

}  // namespace mvcs::vcs
