#include "vcs/ops/Bisect.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <set>

#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Checkout.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/store/MergeState.h"

namespace mvcs::vcs {
namespace {

using objects::ObjectId;
using json = nlohmann::json;

constexpr std::string_view kBisectState = "BISECT_STATE";

struct State {
  std::string start;  // branch name, or commit hex when HEAD was detached
  std::optional<ObjectId> bad;
  std::set<ObjectId> good, skipped;
};

ObjectId id_of(const json& j) {
  auto id = ObjectId::from_hex(j.get<std::string>());
  if (!id) throw objects::CorruptObject("BISECT_STATE: not an object id: " + j.get<std::string>());
  return *id;
}

std::optional<State> read_state(Transaction& txn) {
  auto record = txn.get(Table::State, kBisectState);
  if (!record) return std::nullopt;
  try {
    json j = json::parse(*record);
    State s;
    s.start = j.at("start").get<std::string>();
    if (!j.at("bad").is_null()) s.bad = id_of(j.at("bad"));
    for (const json& g : j.at("good")) s.good.insert(id_of(g));
    for (const json& g : j.at("skipped")) s.skipped.insert(id_of(g));
    return s;
  } catch (const json::exception& e) {
    throw objects::CorruptObject(std::string("BISECT_STATE does not decode: ") + e.what());
  }
}

void write_state(Transaction& txn, const State& s) {
  json good = json::array(), skipped = json::array();
  for (const auto& g : s.good) good.push_back(g.hex());
  for (const auto& g : s.skipped) skipped.push_back(g.hex());
  json j = {{"start", s.start}, {"bad", s.bad ? json(s.bad->hex()) : json(nullptr)}, {"good", good}, {"skipped", skipped}};
  txn.put(Table::State, kBisectState, j.dump());
}

// git's estimate of the steps left for `all` candidates (bisect.c, estimate_bisect_steps).
size_t estimate_steps(size_t all) {
  if (all < 3) return 0;
  size_t n = 0;
  while ((size_t(1) << (n + 1)) <= all) ++n;
  size_t e = size_t(1) << n, x = all - e;
  return e < 3 * x ? n : n - 1;
}

// The next step for `s`: the candidates are the bad commit's ancestors that no good
// commit reaches; the one to test is the candidate whose ancestors among them come
// nearest to half.
BisectStep next_step(const ObjectStore& store, const State& s) {
  BisectStep step;
  step.have_bad = s.bad.has_value();
  step.have_good = !s.good.empty();
  if (!s.bad || s.good.empty()) return step;
  std::set<ObjectId> excluded;
  for (const ObjectId& g : s.good) {
    std::vector<ObjectId> todo{g};
    while (!todo.empty()) {
      ObjectId c = todo.back();
      todo.pop_back();
      if (!excluded.insert(c).second) continue;
      for (const ObjectId& p : store.commit(c).parents) todo.push_back(p);
    }
  }
  if (excluded.count(*s.bad))
    throw Error(ErrorCode::BadInput, "the bad commit " + s.bad->short_hex(7) +
                                         " is an ancestor of a good one: are good and bad the wrong way round?");
  std::map<ObjectId, std::vector<ObjectId>> parents;  // the candidates, with their parents among them
  std::vector<ObjectId> todo{*s.bad};
  while (!todo.empty()) {
    ObjectId c = todo.back();
    todo.pop_back();
    if (excluded.count(c) || parents.count(c)) continue;
    auto& ps = parents[c];
    for (const ObjectId& p : store.commit(c).parents)
      if (!excluded.count(p)) {
        ps.push_back(p);
        todo.push_back(p);
      }
  }
  const size_t all = parents.size();
  // Each testable candidate with how many candidates it reaches (itself included); the
  // best halves them, and of equals the one reaching fewer, as git picks.
  std::vector<std::pair<size_t, ObjectId>> reach;
  for (const auto& [c, ps] : parents) {
    if (c == *s.bad || s.skipped.count(c)) continue;
    std::set<ObjectId> seen;
    std::vector<ObjectId> walk{c};
    while (!walk.empty()) {
      ObjectId x = walk.back();
      walk.pop_back();
      if (!seen.insert(x).second) continue;
      for (const ObjectId& p : parents.at(x)) walk.push_back(p);
    }
    reach.emplace_back(seen.size(), c);
  }
  std::sort(reach.begin(), reach.end());
  std::optional<ObjectId> best;
  size_t best_score = 0, best_reach = 0;
  for (const auto& [n, c] : reach) {
    size_t score = std::min(n, all - n);
    if (!best || score > best_score) best = c, best_score = score, best_reach = n;
  }
  if (!best) {
    step.commit = *s.bad;
    for (const auto& [c, ps] : parents)
      if (c != *s.bad) step.suspects.push_back(c);
    step.kind = step.suspects.empty() ? BisectStep::Kind::Found : BisectStep::Kind::OnlySkipped;
    if (!step.suspects.empty()) step.suspects.insert(step.suspects.begin(), *s.bad);
    return step;
  }
  step.kind = BisectStep::Kind::Testing;
  step.commit = *best;
  step.left = all - best_reach - 1;
  step.steps = estimate_steps(all);
  return step;
}

// Writes `s`, then checks out the next candidate when there is one.
BisectStep advance(Repository& repo, const State& s, Progress* progress) {
  BisectStep step;
  {
    RepoTransaction t(repo, true);
    step = next_step(t.store, s);
    write_state(*t.txn, s);
    t.commit();
  }
  if (step.kind == BisectStep::Kind::Testing) switch_to(repo, step.commit.hex(), true, false, std::nullopt, progress);
  return step;
}

}  // namespace

bool bisect_in_progress(Repository& repo) {
  RepoTransaction t(repo, false);
  return t.txn->contains(Table::State, kBisectState);
}

BisectStep bisect_start(Repository& repo, const std::optional<std::string>& bad, const std::vector<std::string>& good,
                        Progress* progress) {
  if (repo.bare()) throw Error(ErrorCode::Refused, "this operation must be run in a work tree");
  State s;
  {
    RepoTransaction t(repo, false);
    refuse_during_merge(*t.txn, "bisect");
    if (read_state(*t.txn))
      throw Error(ErrorCode::Refused, "a bisect is already in progress; 'mvcs bisect reset' ends it");
    std::optional<ObjectId> head = t.refs.resolve(kHead);
    if (!head) throw Error(ErrorCode::BadRevision, "HEAD does not point to a commit yet (nothing to bisect)");
    auto branch = t.refs.head_branch_name();
    s.start = branch ? *branch : head->hex();
    if (bad) s.bad = resolve_commit(t.store, t.refs, *bad);
    for (const std::string& g : good) s.good.insert(resolve_commit(t.store, t.refs, g));
  }
  return advance(repo, s, progress);
}

BisectStep bisect_mark(Repository& repo, BisectMark mark, const std::vector<std::string>& revs, Progress* progress) {
  State s;
  {
    RepoTransaction t(repo, false);
    auto state = read_state(*t.txn);
    if (!state) throw Error(ErrorCode::Refused, "no bisect in progress; 'mvcs bisect start' begins one");
    s = std::move(*state);
    std::vector<std::string> named = revs.empty() ? std::vector<std::string>{"HEAD"} : revs;
    if (mark == BisectMark::Bad && named.size() > 1)
      throw Error(ErrorCode::BadInput, "'bisect bad' takes at most one revision");
    for (const std::string& rev : named) {
      ObjectId id = resolve_commit(t.store, t.refs, rev);
      if (mark == BisectMark::Bad) s.bad = id;
      else if (mark == BisectMark::Good) s.good.insert(id);
      else s.skipped.insert(id);
    }
  }
  return advance(repo, s, progress);
}

std::string bisect_reset(Repository& repo, Progress* progress) {
  State s;
  {
    RepoTransaction t(repo, false);
    auto state = read_state(*t.txn);
    if (!state) throw Error(ErrorCode::Refused, "no bisect in progress");
    s = std::move(*state);
  }
  bool detached = ObjectId::from_hex(s.start).has_value();
  switch_to(repo, s.start, detached, false, std::nullopt, progress);
  RepoTransaction t(repo, true);
  t.txn->erase(Table::State, kBisectState);
  t.commit();
  return s.start;
}

}  // namespace mvcs::vcs
