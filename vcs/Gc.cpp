#include "vcs/Gc.h"

#include <map>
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

    // Keyframes: where keyframe_due() puts them along each chain, and nowhere else.
    std::vector<std::string> problems;
    std::map<ObjectId, uint64_t> work;  // rebuild work of each version from its keyframe
    std::set<ObjectId> wanted;
    for_each_mesh_version(
        t.store, g,
        [&](const ObjectId& id, const core::Mesh& mesh) {
          uint64_t elements = mesh.face_count() + mesh.vertex_count();
          const auto& base = g.delta_base.at(id);
          uint64_t w = elements + (base && !wanted.count(*base) ? work[*base] : 0);
          if (keyframe_due(w, elements, repo.settings())) {
            wanted.insert(id);
            w = 0;
            if (!t.chain.keyframe(id)) {
              t.chain.write_keyframe(id, mesh);
              ++r.keyframes_written;
            }
          }
          work[id] = w;
          return true;
        },
        problems, progress);
    if (!problems.empty()) throw Error(ErrorCode::Refused, "gc refused: " + problems.front());
    std::vector<std::string> stale;
    t.txn->scan(Table::Keyframes, "", [&](std::string_view key, std::string_view) {
      if (!wanted.count(ObjectId::from_raw(key))) stale.emplace_back(key);
      return true;
    });
    for (const auto& k : stale) t.txn->erase(Table::Keyframes, k);
    r.keyframes_removed += stale.size();
    // Snapshots of dropped keyframes are unreachable now; drop them too.
    {
      std::set<ObjectId> keep;
      t.txn->scan(Table::Keyframes, "", [&](std::string_view, std::string_view v) {
        keep.insert(ObjectId::from_raw(v));
        return true;
      });
      std::vector<std::string> orphans;
      t.txn->scan(Table::Objects, "", [&](std::string_view key, std::string_view value) {
        if (value.size() > 1 && uint8_t(value[1]) == uint8_t(ObjectType::MeshSnapshot) && !keep.count(ObjectId::from_raw(key)))
          orphans.emplace_back(key);
        return true;
      });
      for (const auto& k : orphans) t.txn->erase(Table::Objects, k);
      r.objects_removed += orphans.size();
    }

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
