#include "vcs/history/Log.h"

#include <queue>
#include <regex>
#include <set>

#include "vcs/base/Error.h"
#include "vcs/history/MergeBase.h"
#include "vcs/history/RenameDetection.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/store/FlatTree.h"
#include "vcs/worktree/PathSpec.h"

namespace mvcs::vcs {
using objects::ObjectId;

namespace {

FlatTree files_under(const FlatTree& all, const std::vector<std::string>& specs) {
  FlatTree out;
  for (const auto& [p, e] : all)
    if (path_matches_any(p, specs)) out.emplace(p, e);
  return out;
}

// The commits to start from and those whose ancestors (themselves included) are not shown.
struct Range {
  std::vector<ObjectId> include, exclude;
};

Range parse_range(RepoTransaction& t, const std::vector<std::string>& revisions) {
  Range r;
  auto commit = [&](const std::string& rev) { return resolve_commit(t.store, t.refs, rev.empty() ? "HEAD" : rev); };
  for (const auto& rev : revisions) {
    if (auto dots = rev.find("..."); dots != std::string::npos) {
      ObjectId a = commit(rev.substr(0, dots)), b = commit(rev.substr(dots + 3));
      r.include.push_back(a);
      r.include.push_back(b);
      if (auto base = merge_base(t.store, a, b)) r.exclude.push_back(*base);
    } else if (auto two = rev.find(".."); two != std::string::npos) {
      r.exclude.push_back(commit(rev.substr(0, two)));
      r.include.push_back(commit(rev.substr(two + 2)));
    } else if (rev.size() > 1 && rev[0] == '^') {
      r.exclude.push_back(commit(rev.substr(1)));
    } else {
      r.include.push_back(commit(rev));
    }
  }
  return r;
}

std::set<ObjectId> ancestors(const ObjectStore& store, const std::vector<ObjectId>& from) {
  std::set<ObjectId> seen(from.begin(), from.end());
  std::vector<ObjectId> todo(from.begin(), from.end());
  while (!todo.empty()) {
    ObjectId id = todo.back();
    todo.pop_back();
    for (const auto& p : store.commit(id).parents)
      if (seen.insert(p).second) todo.push_back(p);
  }
  return seen;
}

std::optional<std::regex> compile(const std::optional<std::string>& pattern, bool ignore_case, const char* what) {
  if (!pattern) return std::nullopt;
  auto flags = std::regex::basic | std::regex::nosubs;
  if (ignore_case) flags |= std::regex::icase;
  try {
    return std::regex(*pattern, flags);
  } catch (const std::regex_error& e) {
    throw Error(ErrorCode::BadInput, std::string(what) + ": '" + *pattern + "' is not a regular expression: " + e.what());
  }
}

// The filters that look at the commit alone.
struct CommitFilter {
  std::optional<std::regex> author, grep;
  const LogOptions& o;
  bool passes(const ObjectId& id, const objects::Commit& c) const {
    if (o.only && !o.only->count(id)) return false;
    if (o.since && c.committer.time < *o.since) return false;
    if (o.until && c.committer.time > *o.until) return false;
    if (author && !std::regex_search(c.author.name + " <" + c.author.email + ">", *author)) return false;
    return !grep || std::regex_search(c.message, *grep);
  }
};

}  // namespace

std::vector<LogEntry> log(Repository& repo, const LogOptions& o) {
  RepoTransaction t(repo, false);
  Range range = parse_range(t, o.revisions);
  const std::set<ObjectId> hidden = range.exclude.empty() ? std::set<ObjectId>{} : ancestors(t.store, range.exclude);
  CommitFilter filter{compile(o.author, o.ignore_case, "--author"), compile(o.grep, o.ignore_case, "--grep"), o};
  // Newest committer date first; among equal dates, first queued first. A parent is
  // queued only when a child is shown, so equal dates never put it before that child.
  struct Item {
    int64_t time;
    uint64_t seq;
    ObjectId id;
    bool operator<(const Item& b) const { return time != b.time ? time < b.time : seq > b.seq; }
  };
  std::priority_queue<Item> queue;
  std::set<ObjectId> seen;
  uint64_t seq = 0;
  auto enqueue = [&](const ObjectId& id) {
    if (!hidden.count(id) && seen.insert(id).second) queue.push({t.store.commit(id).committer.time, seq++, id});
  };
  for (const auto& id : range.include) enqueue(id);
  std::vector<LogEntry> out;
  std::vector<std::string> followed = o.paths;  // with --follow: the path's older name
  const bool limited = !o.paths.empty();
  while (!queue.empty()) {
    Item it = queue.top();
    queue.pop();
    objects::Commit c = t.store.commit(it.id);
    const bool passes = filter.passes(it.id, c);
    bool show = passes;
    FlatTree mine, parent;
    // Path-limited, every commit is looked at: --follow must see each rename.
    if (limited || (passes && o.with_changes)) {
      mine = read_flat_tree(t.store, c.tree);
      if (!c.parents.empty()) parent = read_commit_files(t.store, c.parents[0]);
      if (limited) {
        FlatTree all_mine = std::move(mine), all_parent = std::move(parent);
        mine = files_under(all_mine, followed);
        parent = files_under(all_parent, followed);
        show = passes && mine != parent;
        if (o.follow && show && parent.empty() && !c.parents.empty())
          if (auto from = rename_source(t.chain, all_parent, all_mine, followed.at(0))) {
            parent = files_under(all_parent, {*from});
            followed = {*from};
          }
      }
    }
    size_t parents = o.first_parent ? std::min<size_t>(1, c.parents.size()) : c.parents.size();
    for (size_t i = 0; i < parents; ++i) enqueue(c.parents[i]);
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
