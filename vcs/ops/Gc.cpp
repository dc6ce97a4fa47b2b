#include "vcs/ops/Gc.h"

#include <map>
#include <set>

#include "objects/MeshSnapshot.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/store/ObjectGraph.h"
#include "vcs/repo/RepoTransaction.h"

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

    // Keyframes first: where keyframe_due() puts them along each chain, and nowhere else.
    std::vector<std::string> problems;
    std::map<ObjectId, uint64_t> work;  // chain work of each version since its keyframe
    std::set<ObjectId> wanted;
    for_each_mesh_version(
        t.store, g,
        [&](const ObjectId& id, const core::Mesh& mesh) {
          uint64_t elements = mesh.face_count() + mesh.vertex_count();
          const auto& base = g.delta_base.at(id);
          size_t bytes = 0;
          t.store.delta_summary(id, &bytes);
          uint64_t w = (base && !wanted.count(*base) ? work[*base] : 0) + chain_step_work(base, bytes);
          if (keyframe_due(w, elements, repo.settings())) {
            wanted.insert(id);
            w = 0;
            // A keyframe from before keyframes were deltas is a whole snapshot: rewritten.
            const auto kf = t.chain.keyframe(id);
            if (!kf || t.store.type_of(*kf) == ObjectType::MeshSnapshot) {
              t.chain.write_keyframe(id, mesh);
              ++r.keyframes_written;
            }
          }
          work[id] = w;
          return true;
        },
        problems, progress);
    if (!problems.empty()) throw Error(ErrorCode::Refused, "gc refused: " + problems.front());

    // Then one sweep: keyframes not wanted, and objects neither reachable nor the
    // object of a kept keyframe.
    std::set<ObjectId> kept_keyframes;
    std::vector<std::string> doomed, doomed_keyframes;
    t.txn->scan(Table::Keyframes, "", [&](std::string_view key, std::string_view value) {
      if (key.size() == ObjectId::kSize && wanted.count(ObjectId::from_raw(key)) && value.size() == ObjectId::kSize)
        kept_keyframes.insert(ObjectId::from_raw(value));
      else
        doomed_keyframes.emplace_back(key);
      return true;
    });
    t.txn->scan(Table::Objects, "", [&](std::string_view key, std::string_view value) {
      r.bytes_before += value.size();
      ObjectId id = ObjectId::from_raw(key);
      auto it = g.reachable.find(id);
      bool keep = kept_keyframes.count(id) || (it != g.reachable.end() && !g.keyframe_only.count(id));
      if (!keep) doomed.emplace_back(key);
      return true;
    });
    for (const auto& k : doomed_keyframes) t.txn->erase(Table::Keyframes, k);
    for (const auto& k : doomed) t.txn->erase(Table::Objects, k);
    r.objects_removed = doomed.size();
    r.keyframes_removed = doomed_keyframes.size();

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
