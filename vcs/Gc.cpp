#include "vcs/Gc.h"

#include <set>

#include "objects/MeshSnapshot.h"
#include "vcs/Error.h"
#include "vcs/FlatTree.h"
#include "vcs/ObjectGraph.h"
#include "vcs/RepoTransaction.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

GcReport gc(Repository& repo, Progress* progress) {
  GcReport r;
  {
    RepoTransaction t(repo, true);
    ObjectGraph g = walk_objects(t.store, false, progress);
    if (!g.problems.empty())
      throw Error(ErrorCode::Refused, "gc refused: the repository has problems (run mvcs fsck): " + g.problems.front());

    std::vector<std::string> doomed, doomed_keyframes;
    t.txn->scan(Table::Objects, "", [&](std::string_view key, std::string_view value) {
      r.bytes_before += value.size();
      if (!g.reachable.count(ObjectId::from_raw(key))) doomed.emplace_back(key);
      return true;
    });
    t.txn->scan(Table::Keyframes, "", [&](std::string_view key, std::string_view) {
      if (key.size() != ObjectId::kSize || !g.reachable.count(ObjectId::from_raw(key))) doomed_keyframes.emplace_back(key);
      return true;
    });
    for (const auto& k : doomed) t.txn->erase(Table::Objects, k);
    for (const auto& k : doomed_keyframes) t.txn->erase(Table::Keyframes, k);
    r.objects_removed = doomed.size();
    r.keyframes_removed = doomed_keyframes.size();

    // Keyframes: one every interval along each chain, and one at each version a ref or
    // the index points to, so checking out a branch tip decodes one snapshot.
    std::set<ObjectId> tips;
    for (const auto& [path, e] : t.index.all())
      if (e.kind == objects::EntryKind::Mesh) tips.insert(e.id);
    for (const auto& [ref, id] : t.refs.list(kBranchPrefix))
      for (const auto& [path, f] : read_commit_files(t.store, id))
        if (f.kind == objects::EntryKind::Mesh) tips.insert(f.id);
    std::vector<std::string> problems;
    const uint64_t interval = uint64_t(repo.settings().keyframe_interval);
    for_each_mesh_version(
        t.store, g,
        [&](const ObjectId& id, const core::Mesh& mesh) {
          uint64_t depth = t.store.delta_summary(id).depth;
          bool want = depth % interval == 0 || (tips.count(id) && depth > 1);
          if (want && !t.chain.keyframe(id)) {
            t.chain.write_keyframe(id, mesh);
            ++r.keyframes_written;
          }
          return true;
        },
        problems, progress);
    if (!problems.empty()) throw Error(ErrorCode::Refused, "gc refused: " + problems.front());

    // Recompress everything kept at the gc level.
    ObjectStore dense(*t.txn, repo.settings().gc_level);
    std::vector<ObjectId> ids;
    t.txn->scan(Table::Objects, "", [&](std::string_view key, std::string_view) {
      ids.push_back(ObjectId::from_raw(key));
      return true;
    });
    ProgressScope bar(progress, "Compressing objects", ids.size());
    uint64_t done = 0;
    for (const ObjectId& id : ids) {
      bar.advance(++done);
      StoredObject o = t.store.read(id);
      dense.put_with_id(id, o.type, o.bytes);
      r.bytes_after += t.store.stored_size(id);
    }
    r.objects_kept = ids.size();
    t.commit();
  }
  r.compacted = repo.backend().compact();
  return r;
}

}  // namespace mvcs::vcs
