#include "vcs/history/OperationHistory.h"

#include <algorithm>
#include <map>

#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"

namespace mvcs::vcs {

OperationHistory operation_history(Repository& repo, const std::string& path, const std::string& revision) {
  RepoTransaction t(repo, false);
  std::vector<std::pair<objects::ObjectId, objects::Commit>> chain;
  std::optional<objects::ObjectId> cur = resolve_commit(t.store, t.refs, revision);
  while (cur) {
    objects::Commit c = t.store.commit(*cur);
    auto parent = c.parents.empty() ? std::nullopt : std::optional(c.parents[0]);
    chain.emplace_back(*cur, std::move(c));
    cur = parent;
  }
  std::reverse(chain.begin(), chain.end());
  OperationHistory h;
  std::map<objects::ObjectId, uint32_t> states;  // content -> number; 0 is "no mesh"
  auto state_of = [&](const std::optional<objects::ObjectId>& content) -> uint32_t {
    if (!content) return 0;
    return states.try_emplace(*content, uint32_t(states.size() + 1)).first->second;
  };
  bool seen = false;
  std::optional<objects::ObjectId> prev;
  for (auto& [id, c] : chain) {
    FlatTree files = read_flat_tree(t.store, c.tree);
    auto it = files.find(path);
    std::optional<objects::ObjectId> now = it == files.end() ? std::nullopt : std::optional(it->second.content);
    if (now) seen = true;
    if (!seen) continue;
    if (!c.operations.empty()) {
      uint32_t ci = uint32_t(h.commits.size());
      h.commits.push_back(id);
      bool changed = now != prev;
      for (size_t k = 0; k < c.operations.size(); ++k) {
        const auto& op = c.operations[k];
        bool last = k + 1 == c.operations.size();
        uint32_t st = changed && !last ? state_of(prev) : state_of(now);
        h.recorded.push_back(op);
        h.ops.push_back({op.op, op.tag, st});
        h.commit_of.push_back(ci);
      }
    }
    prev = now;
  }
  if (!seen) throw Error(ErrorCode::NotFound, "'" + path + "' is in no commit of " + revision);
  return h;
}

}  // namespace mvcs::vcs
