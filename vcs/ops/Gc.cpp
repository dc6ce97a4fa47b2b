#include "vcs/ops/Gc.h"

#include <map>
#include <set>

#include "objects/ContentHash.h"
#include "objects/MeshSnapshot.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/store/ObjectGraph.h"
#include "vcs/store/ObjectPack.h"
#include "vcs/store/RefLog.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

namespace {

uint64_t stored_bytes(Transaction& txn) {
  uint64_t bytes = 0;
  for (Table table : {Table::Objects, Table::Packs})
    txn.scan(table, "", [&](std::string_view, std::string_view value) {
      bytes += value.size();
      return true;
    });
  return bytes;
}

// Pack order: by kind (commits, then tags, trees, deltas, snapshots, blobs), each in the
// walk's order, so a block holds one kind's neighbours in history.
std::vector<ObjectId> pack_order(const ObjectStore& store, const ObjectGraph& g, const std::vector<ObjectId>& kept) {
  const ObjectType kinds[] = {ObjectType::Commit, ObjectType::Tag, ObjectType::Tree,
                              ObjectType::MeshDelta, ObjectType::MeshSnapshot, ObjectType::Blob};
  std::map<ObjectType, std::vector<ObjectId>> by_kind;
  for (const ObjectId& id : kept) {
    auto known = g.reachable.find(id);  // the walk read every kept object but this gc's keyframes
    by_kind[known != g.reachable.end() ? known->second : *store.type_of(id)].push_back(id);
  }
  std::vector<ObjectId> order;
  for (ObjectType k : kinds) order.insert(order.end(), by_kind[k].begin(), by_kind[k].end());
  return order;
}

// Every kept object small enough goes into a new pack, the others stay loose at the gc
// level; loose copies of packed objects and everything not kept go. Each kept object is
// read (and its hash checked) before, and read back from the new pack after: a pack
// that does not give back every object it should is an error, and the transaction, with
// everything gc did, is discarded.
void repack(ObjectStore& store, const ObjectGraph& g, const std::vector<ObjectId>& kept, int level,
            Progress* progress) {
  Transaction& txn = store.transaction();
  ObjectStore dense(txn, level);
  PackWriter writer(txn);
  std::set<ObjectId> packed, loose;
  std::vector<ObjectId> order = pack_order(store, g, kept);
  ProgressScope bar(progress, "Compressing objects", order.size());
  uint64_t done = 0;
  for (const ObjectId& id : order) {
    bar.advance(++done);
    StoredObject o = store.read(id);
    if (o.bytes.size() <= kMaxPackedObject) {
      writer.add(id, o.type, o.bytes);
      packed.insert(id);
    } else {
      dense.put_with_id(id, o.type, o.bytes);
      loose.insert(id);
    }
  }
  writer.finish();
  std::vector<std::string> doomed;
  txn.scan(Table::Objects, "", [&](std::string_view key, std::string_view) {
    if (!loose.count(ObjectId::from_raw(key))) doomed.emplace_back(key);
    return true;
  });
  for (const auto& k : doomed) txn.erase(Table::Objects, k);
  store.reload_pack();

  ObjectPack fresh(txn);
  auto problems = fresh.check();
  size_t found = 0;
  fresh.for_each([&](const ObjectId& id, const StoredObject& o) {
    if (!packed.count(id) || objects::hash_object(o.type, o.bytes) != id)
      problems.push_back("object " + id.hex() + " does not read back from the new pack");
    ++found;
    return problems.empty();
  });
  if (problems.empty() && found != packed.size()) problems.push_back("the new pack lost objects");
  if (!problems.empty()) throw Error(ErrorCode::Io, "gc: " + problems.front() + "; nothing was changed");
}

}  // namespace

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
    std::vector<std::string> doomed_keyframes;
    t.txn->scan(Table::Keyframes, "", [&](std::string_view key, std::string_view value) {
      if (key.size() == ObjectId::kSize && wanted.count(ObjectId::from_raw(key)) && value.size() == ObjectId::kSize)
        kept_keyframes.insert(ObjectId::from_raw(value));
      else
        doomed_keyframes.emplace_back(key);
      return true;
    });
    for (const auto& k : doomed_keyframes) t.txn->erase(Table::Keyframes, k);
    r.keyframes_removed = doomed_keyframes.size();
    std::vector<ObjectId> kept;
    for (const ObjectId& id : g.order)
      if (!g.keyframe_only.count(id) || kept_keyframes.count(id)) kept.push_back(id);
    for (const ObjectId& id : kept_keyframes)
      if (!g.reachable.count(id)) kept.push_back(id);  // written by this gc
    r.bytes_before = stored_bytes(*t.txn);
    const size_t before = t.store.count();
    repack(t.store, g, kept, repo.settings().gc_level, progress);
    RefLog(*t.txn).pack(repo.settings().gc_level);
    r.objects_kept = kept.size();
    r.objects_removed = before - kept.size();
    r.bytes_after = stored_bytes(*t.txn);
    t.commit();
  }
  r.compacted = repo.backend().compact();
  return r;
}

}  // namespace mvcs::vcs
