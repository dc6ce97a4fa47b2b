#include "vcs/MeshChain.h"

#include <vector>

#include "objects/CorruptObject.h"
#include "objects/MeshDelta.h"
#include "objects/MeshSnapshot.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

namespace {
constexpr size_t kCacheSize = 3;
}

std::shared_ptr<const core::Mesh> MeshChain::cached(const ObjectId& id) const {
  for (const auto& [k, m] : cache_)
    if (k == id) return m;
  return nullptr;
}

void MeshChain::remember(const ObjectId& id, std::shared_ptr<const core::Mesh> mesh) {
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if (it->first == id) {
      cache_.erase(it);
      break;
    }
  cache_.emplace_front(id, std::move(mesh));
  if (cache_.size() > kCacheSize) cache_.pop_back();
}

std::optional<ObjectId> MeshChain::keyframe(const ObjectId& delta) const {
  auto v = store_.transaction().get(Table::Keyframes, delta.raw());
  if (!v || v->size() != ObjectId::kSize) return std::nullopt;
  return ObjectId::from_raw(*v);
}

void MeshChain::write_keyframe(const ObjectId& delta, const core::Mesh& mesh) {
  ObjectId snap = store_.put(ObjectType::MeshSnapshot, objects::encode_snapshot(mesh));
  store_.transaction().put(Table::Keyframes, delta.raw(), snap.raw());
}

std::shared_ptr<const core::Mesh> MeshChain::load(const ObjectId& id, bool verify) {
  if (auto m = cached(id)) return m;
  // Walk back to a mesh we already have: cached, keyframed, or the empty mesh.
  std::vector<std::pair<ObjectId, objects::MeshDelta>> chain;
  std::shared_ptr<const core::Mesh> mesh;
  std::optional<ObjectId> cur = id;
  while (cur) {
    if ((mesh = cached(*cur))) break;
    if (!verify) {
      if (auto snap = keyframe(*cur)) {
        mesh = std::make_shared<const core::Mesh>(
            objects::decode_snapshot(store_.read(*snap, ObjectType::MeshSnapshot).bytes));
        break;
      }
    }
    objects::MeshDelta d = store_.delta(*cur);
    std::optional<ObjectId> base = d.base;
    chain.emplace_back(*cur, std::move(d));
    if (chain.size() > (1u << 24)) throw objects::CorruptObject("mesh delta chain does not end");
    cur = base;
  }
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
    mesh = std::make_shared<const core::Mesh>(objects::apply_delta(mesh.get(), it->second));
    if (verify && objects::mesh_content_id(*mesh) != it->second.result)
      throw objects::CorruptObject("mesh delta " + it->first.hex() + " does not rebuild its content " +
                                   it->second.result.hex());
  }
  remember(id, mesh);
  return mesh;
}

StoredMesh MeshChain::store(const core::Mesh& mesh, const ObjectId& content, const std::optional<ObjectId>& base) {
  std::shared_ptr<const core::Mesh> parent;
  uint64_t depth = 0;
  if (base) {
    parent = load(*base);
    depth = store_.delta_summary(*base).depth;
  }
  objects::MeshDelta d = objects::compute_delta(parent.get(), mesh, base, depth);
  d.result = content;
  ObjectId id = store_.put(ObjectType::MeshDelta, objects::encode_delta(d));
  if (d.depth % uint64_t(settings_.keyframe_interval) == 0 && !keyframe(id)) write_keyframe(id, mesh);
  return {id, content, d.faces_added, d.faces_deleted};
}

}  // namespace mvcs::vcs
