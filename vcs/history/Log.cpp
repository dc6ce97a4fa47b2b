#include "vcs/history/Log.h"

#include <queue>
#include <set>

#include "vcs/store/FlatTree.h"
#include "vcs/worktree/PathSpec.h"
#include "vcs/history/RenameDetection.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"

namespace mvcs::vcs {
using objects::ObjectId;

namespace {

FlatTree files_under(const FlatTree& all, const std::string& spec) {
  FlatTree out;
  for (const auto& [p, e] : all)
    if (path_matches(p, spec)) out.emplace(p, e);
  return out;
}

}  // namespace

std::vector<LogEntry> log(Repository& repo, const LogOptions& o) {
  RepoTransaction t(repo, false);
  ObjectId start = resolve_commit(t.store, t.refs, o.revision);
  // Newest committer date first; among equal dates, first queued first. A parent is
  // queued only when a child is shown, so equal dates never put it before that child.
  struct Item {
    int64_t time;
    uint64_t seq;
    ObjectId id;
    bool operator<(const Item& b) const { return time != b.time ? time < b.time : seq > b.seq; }
  };
  std::priority_queue<Item> queue;
  std::set<ObjectId> seen{start};
  uint64_t seq = 0;
  queue.push({t.store.commit(start).committer.time, seq++, start});
  std::vector<LogEntry> out;
  std::string followed = o.path.value_or("");  // with --follow: the path's older name
  while (!queue.empty()) {
    Item it = queue.top();
    queue.pop();
    objects::Commit c = t.store.commit(it.id);
    bool show = true;
    FlatTree mine, parent;
    if (o.path || o.with_changes) {
      mine = read_flat_tree(t.store, c.tree);
      if (!c.parents.empty()) parent = read_commit_files(t.store, c.parents[0]);
      if (o.path) {
        FlatTree all_mine = std::move(mine), all_parent = std::move(parent);
        mine = files_under(all_mine, followed);
        parent = files_under(all_parent, followed);
        show = mine != parent;
        if (o.follow && show && parent.empty() && !c.parents.empty())
          if (auto from = rename_source(t.chain, all_parent, all_mine, followed)) {
            parent = files_under(all_parent, *from);
            followed = *from;
          }
      }
    }
    size_t parents = o.first_parent ? std::min<size_t>(1, c.parents.size()) : c.parents.size();
    for (size_t i = 0; i < parents; ++i)
      if (seen.insert(c.parents[i]).second) queue.push({t.store.commit(c.parents[i]).committer.time, seq++, c.parents[i]});
    if (show) {
      std::vector<PathChange> changes;
      if (o.with_changes) changes = compare_trees(t.chain, parent, mine);
      out.push_back({it.id, std::move(c), std::move(changes)});
      if (o.max_count && out.size() >= o.max_count) break;
    }
  }
  return out;
}

std::vector<PathChange> commit_changes(Repository& repo, const ObjectId& commit) {
  RepoTransaction t(repo, false);
  objects::Commit c = t.store.commit(commit);
  FlatTree parent = c.parents.empty() ? FlatTree{} : read_commit_files(t.store, c.parents[0]);
  return compare_trees(t.chain, parent, read_flat_tree(t.store, c.tree));
}

}  // namespace mvcs::vcs
