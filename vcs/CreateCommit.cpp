#include "vcs/CreateCommit.h"

#include "vcs/Error.h"
#include "vcs/FlatTree.h"
#include "vcs/RepoTransaction.h"
#include "vcs/Staging.h"

namespace mvcs::vcs {

CommitResult create_commit(Repository& repo, const CommitOptions& o, Progress* progress) {
  if (o.message.find_first_not_of(" \t\n") == std::string::npos)
    throw Error(ErrorCode::BadInput, "aborting commit due to empty commit message");
  RepoTransaction t(repo, true);
  CommitResult r;
  r.parent = t.refs.resolve(kHead);
  if (auto b = t.refs.head_branch()) r.branch = b->substr(kBranchPrefix.size());
  FlatTree head = read_commit_files(t.store, r.parent);
  auto index = t.index.all();
  if (o.all) {
    ProgressScope bar(progress, "Staging", index.size());
    uint64_t done = 0;
    for (auto it = index.begin(); it != index.end();) {
      bar.advance(++done);
      std::optional<WorkFile> loaded;
      WorkState w = compare_work_file(repo.work_tree(), it->first, it->second, &loaded);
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
  FlatTree files;
  for (const auto& [path, e] : index) files[path] = FileEntry{e.kind, e.executable, e.id, e.content};
  r.changes = compare_trees(t.chain, head, files);
  if (r.changes.empty() && !o.allow_empty) {
    r.nothing_to_commit = true;
    return r;
  }
  objects::Commit c;
  c.tree = write_flat_tree(t.store, files);
  if (r.parent) c.parents.push_back(*r.parent);
  c.author = o.author;
  c.committer = o.committer;
  c.message = o.message;
  if (c.message.back() != '\n') c.message += '\n';
  c.operations = o.operations;
  r.id = t.store.put(objects::ObjectType::Commit, objects::encode_commit(c));
  t.refs.update_head(r.id, r.parent);
  t.commit();
  return r;
}

}  // namespace mvcs::vcs
