#include "vcs/ops/CreateCommit.h"

#include <fstream>
#include <iterator>

#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/repo/Hooks.h"
#include "vcs/store/MergeState.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/worktree/Staging.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {

namespace {

using IndexMap = std::map<std::string, IndexEntry>;

// -a: stages modified and deleted tracked files into `index` and the store's index.
void stage_tracked(Repository& repo, RepoTransaction& t, IndexMap& index, const FlatTree& head, Progress* progress) {
  ProgressScope bar(progress, "Staging", index.size());
  uint64_t done = 0;
  for (auto it = index.begin(); it != index.end();) {
    bar.advance(++done);
    std::optional<WorkFile> loaded;
    WorkState w =
        compare_work_file(repo.work_tree(), it->first, it->second, &loaded, true, rebuild_base(t.chain, head, it->first));
    if (w == WorkState::Deleted) {
      t.index.remove(it->first);
      it = index.erase(it);
      continue;
    }
    if (w == WorkState::Modified) {
      if (!loaded) loaded = read_work_file(repo.work_tree(), it->first);
      auto h = head.find(it->first);
      it->second = stage_file(t.store, t.chain, *loaded, h == head.end() ? std::nullopt : std::optional(h->second),
                              it->second);
      t.index.put(it->first, it->second);
    }
    ++it;
  }
}

// The files the new commit's changes are counted against: HEAD's, or with amend, those
// of HEAD's first parent.
struct Base {
  std::optional<objects::ObjectId> head;  // what HEAD is now (compare-and-swap)
  std::optional<objects::Commit> amended;
  FlatTree head_files, files;
};

Base read_base(RepoTransaction& t, bool amend) {
  Base b;
  b.head = t.refs.resolve(kHead);
  if (amend) {
    if (!b.head) throw Error(ErrorCode::BadRevision, "you have nothing to amend (no commits on this branch yet)");
    b.amended = t.store.commit(*b.head);
  }
  b.head_files = read_commit_files(t.store, b.head);
  b.files = amend ? (b.amended->parents.empty() ? FlatTree{} : read_commit_files(t.store, b.amended->parents[0]))
                  : b.head_files;
  return b;
}

// git's "whitespace" cleanup: no trailing spaces, no leading or trailing blank lines.
std::string clean_message(const std::string& text) {
  std::vector<std::string> lines;
  std::string line;
  for (size_t i = 0; i <= text.size(); ++i) {
    if (i == text.size() || text[i] == '\n') {
      while (!line.empty() && (line.back() == ' ' || line.back() == '\t' || line.back() == '\r')) line.pop_back();
      lines.push_back(line);
      line.clear();
    } else {
      line += text[i];
    }
  }
  size_t a = 0, b = lines.size();
  while (a < b && lines[a].empty()) ++a;
  while (b > a && lines[b - 1].empty()) --b;
  std::string out;
  for (size_t i = a; i < b; ++i) {
    if (i > a && lines[i].empty() && lines[i - 1].empty()) continue;
    out += lines[i] + "\n";
  }
  return out;
}

void put_back(Repository& repo, const IndexMap& saved) {
  RepoTransaction t(repo, true);
  t.index.clear();
  for (const auto& [p, e] : saved) t.index.put(p, e);
  t.commit();
}

}  // namespace

CommitResult create_commit(Repository& repo, const CommitOptions& o, Progress* progress) {
  bool blank = o.message.find_first_not_of(" \t\n") == std::string::npos;
  if (blank && !(o.amend && o.message.empty()))
    throw Error(ErrorCode::BadInput, "aborting commit due to empty commit message");
  {
    RepoTransaction t(repo, false);
    refuse_during_merge(*t.txn, "commit");
  }
  std::string message = o.message;
  bool hooks = o.run_hooks && o.verify && (hook_present(repo, "pre-commit") || hook_present(repo, "commit-msg"));
  std::optional<IndexMap> saved;  // the index before -a, when the hooks made us write it early
  if (hooks) {
    {
      RepoTransaction t(repo, true);
      Base base = read_base(t, o.amend);
      IndexMap index = t.index.all();
      IndexMap before = index;
      if (o.all) stage_tracked(repo, t, index, base.head_files, progress);
      if (compare_trees(t.chain, base.files, staged_files(index)).empty() && !o.allow_empty && !o.amend) {
        CommitResult r;
        r.nothing_to_commit = true;
        return r;  // the transaction aborts: the index stays as it was
      }
      if (o.all) {
        t.commit();
        saved = std::move(before);
      }
    }
    try {
      HookRun run;
      run.env = o.hook_env;
      auto status = run_hook(repo, "pre-commit", run);
      if (status && *status != 0)
        throw Error(ErrorCode::HookFailed, "the pre-commit hook failed (exit " + std::to_string(*status) +
                                               "); nothing was committed (--no-verify skips it)");
      if (message.empty()) {
        RepoTransaction t(repo, false);
        message = read_base(t, true).amended->message;
      }
      std::filesystem::path msg_file = repo.dir() / "COMMIT_EDITMSG";
      write_file_atomic(msg_file, message, false);
      run.args = {msg_file.string()};
      status = run_hook(repo, "commit-msg", run);
      if (status && *status != 0)
        throw Error(ErrorCode::HookFailed, "the commit-msg hook failed (exit " + std::to_string(*status) +
                                               "); nothing was committed (--no-verify skips it)");
      message = clean_message(read_file(msg_file));
      if (message.empty()) throw Error(ErrorCode::BadInput, "aborting commit due to empty commit message");
    } catch (...) {
      if (saved) put_back(repo, *saved);
      throw;
    }
  }

  CommitResult r;
  try {
    RepoTransaction t(repo, true);
    Base base = read_base(t, o.amend);
    r.parent = base.head;
    r.branch = t.refs.head_branch_name();
    IndexMap index = t.index.all();
    if (o.all && !saved) stage_tracked(repo, t, index, base.head_files, progress);
    FlatTree files = staged_files(index);
    r.changes = compare_trees(t.chain, base.files, files);
    if (r.changes.empty() && !o.allow_empty && !o.amend) {
      r.nothing_to_commit = true;
      if (saved) put_back(repo, *saved);
      return r;
    }
    objects::Commit c;
    c.tree = write_flat_tree(t.store, files);
    if (o.amend) {
      c.parents = base.amended->parents;
      c.author = o.reset_author ? o.author : base.amended->author;
      if (message.empty()) message = base.amended->message;
    } else if (r.parent) {
      c.parents.push_back(*r.parent);
    }
    if (!o.amend) c.author = o.author;
    c.committer = o.committer;
    c.message = message;
    if (c.message.back() != '\n') c.message += '\n';
    c.operations = o.operations;
    r.message = c.message;
    if (o.amend) r.parent = c.parents.empty() ? std::nullopt : std::optional(c.parents[0]);
    r.id = t.store.put(objects::ObjectType::Commit, objects::encode_commit(c));
    const char* kind = o.amend ? "commit (amend): " : base.head ? "commit: " : "commit (initial): ";
    t.refs.update_head(r.id, base.head, kind + reflog_subject(c.message));
    t.commit();
  } catch (...) {
    if (saved) put_back(repo, *saved);
    throw;
  }
  if (o.run_hooks) {
    HookRun run;
    run.env = o.hook_env;
    run_hook(repo, "post-commit", run);
  }
  return r;
}

}  // namespace mvcs::vcs
