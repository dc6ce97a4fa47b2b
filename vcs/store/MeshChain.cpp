#include "vcs/store/MeshChain.h"

#include <future>
#include <vector>

#include "core/MeshFile.h"
#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"
#include "objects/DeltaChain.h"
#include "objects/MeshDelta.h"
#include "objects/MeshSnapshot.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

namespace {
constexpr size_t kCacheSize = 3;
// A delta takes its base's layout only while the step count to a stored layout stays
// below this, so finding a version's layout reads a bounded number of deltas however
// long its history (the layout is stored again, once per this many versions).
constexpr uint64_t kMaxLayoutHops = 16;
uint64_t elements(const core::Mesh& m) { return m.face_count() + m.vertex_count(); }
}  // namespace

uint64_t chain_step_work(const std::optional<objects::ObjectId>& base_delta, size_t encoded_bytes) {
  // A chain's first version is decoded like a keyframe: what a keyframe would save is the
  // work of the versions after it.
  if (!base_delta) return 0;
  // Measured on the 496k-face ogre: decoding a delta and composing its runs cost about
  // two materialized elements per byte of its encoding; reading an object at all, a few
  // hundred.
  constexpr uint64_t kObjectRead = 256, kPerByte = 2;
  return kObjectRead + kPerByte * encoded_bytes;
}

bool keyframe_due(uint64_t chain_work, uint64_t elements, const StoreSettings& settings) {
  const uint64_t work = chain_work + elements;
  return work > uint64_t(settings.keyframe_factor) * elements && work > uint64_t(settings.keyframe_floor);
}

const MeshChain::Cached* MeshChain::cached(const ObjectId& id) const {
  for (const auto& c : cache_)
    if (c.id == id) return &c;
  return nullptr;
}

void MeshChain::remember(Cached entry) {
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if (it->id == entry.id) {
      cache_.erase(it);
      break;
    }
  cache_.push_front(std::move(entry));
  if (cache_.size() > kCacheSize) cache_.pop_back();
}

uint64_t MeshChain::chain_work(const ObjectId& delta) const {
  uint64_t work = 0;
  std::optional<ObjectId> cur = delta;
  for (uint64_t steps = 0; cur && !keyframe(*cur); ++steps) {
    if (steps > (1u << 24)) throw objects::CorruptObject("mesh delta chain does not end");
    size_t bytes = 0;
    objects::DeltaSummary s = store_.delta_summary(*cur, &bytes);
    work += chain_step_work(s.base, bytes);
    cur = s.base;
  }
  return work;
}

std::optional<ObjectId> MeshChain::keyframe(const ObjectId& delta) const {
  auto v = store_.transaction().get(Table::Keyframes, delta.raw());
  if (!v || v->size() != ObjectId::kSize) return std::nullopt;
  return ObjectId::from_raw(*v);
}

ObjectId MeshChain::put_delta(const objects::MeshDelta& d, size_t& encoded_size) {
  const std::string bytes = objects::encode_delta(d);
  encoded_size = bytes.size();
  // Nothing is stored that cannot be read back: the bytes must decode to this delta.
  // The check runs on a second core while the store hashes and compresses; if it fails
  // the caller's transaction, which holds the put, is never committed.
  std::future<bool> reads_back = std::async(std::launch::async, [&bytes, &d] {
    try {
      return objects::decode_delta(bytes) == d;
    } catch (const objects::CorruptObject&) {
      return false;
    }
  });
  const ObjectId id = store_.put(ObjectType::MeshDelta, bytes);
  if (!reads_back.get())
    throw Error(ErrorCode::BadInput, "this mesh cannot be stored exactly (its encoding does not read back, a bug in "
                                     "mvcs to report); nothing was stored");
  return id;
}

// A keyframe is the mesh as a first version, in the canonical layout: the layout
// comes from the chain, the keyframe only spares rebuilding the mesh.
void MeshChain::write_keyframe(const ObjectId& delta, const core::Mesh& mesh) {
  objects::MeshDelta whole = objects::compute_delta(nullptr, mesh, std::nullopt, 0);
  whole.result = store_.delta_summary(delta).result;
  size_t encoded = 0;
  const ObjectId kf = put_delta(whole, encoded);
  store_.transaction().put(Table::Keyframes, delta.raw(), kf.raw());
}

core::Mesh MeshChain::keyframe_mesh(const ObjectId& keyframe) const {
  if (store_.type_of(keyframe) == ObjectType::MeshSnapshot)
    return objects::decode_snapshot(store_.read(keyframe, ObjectType::MeshSnapshot).bytes);
  const objects::MeshDelta whole = store_.delta(keyframe);
  if (whole.base) throw objects::CorruptObject("keyframe " + keyframe.hex() + " is a delta with a base");
  return objects::apply_delta(nullptr, whole);
}

std::shared_ptr<const core::Mesh> MeshChain::load(const ObjectId& id) { return load_counting(id).mesh; }

MeshChain::Cached MeshChain::load_counting(const ObjectId& id) {
  if (const Cached* c = cached(id)) return *c;
  // Walk back to a mesh we already have: cached, keyframed, or the empty mesh.
  std::vector<std::pair<ObjectId, objects::MeshDelta>> chain;
  std::shared_ptr<const core::Mesh> mesh;
  uint64_t work = 0;
  std::optional<ObjectId> cur = id;
  while (cur) {
    if (const Cached* c = cached(*cur)) {
      mesh = c->mesh;
      work = c->work;
      break;
    }
    if (auto kf = keyframe(*cur)) {
      mesh = std::make_shared<const core::Mesh>(keyframe_mesh(*kf));
      break;
    }
    size_t bytes = 0;
    objects::MeshDelta d = store_.delta(*cur, &bytes);
    work += chain_step_work(d.base, bytes);
    std::optional<ObjectId> base = d.base;
    chain.emplace_back(*cur, std::move(d));
    if (chain.size() > (1u << 24)) throw objects::CorruptObject("mesh delta chain does not end");
    cur = base;
  }
  // The deltas are decoded already: take the layout from them rather than inflating
  // the newest one again when the file is written.
  for (size_t i = 0; i < chain.size(); ++i) {
    const objects::MeshDelta& d = chain[i].second;
    if (d.layout_ref == objects::LayoutRef::SameAsBase) continue;
    layout_cache_ = ResolvedLayout{
        id, d.layout_ref == objects::LayoutRef::Explicit ? d.layout : core::layout::FileLayout{}, uint64_t(i)};
    break;
  }
  std::vector<const objects::MeshDelta*> oldest_first;
  oldest_first.reserve(chain.size());
  for (auto it = chain.rbegin(); it != chain.rend(); ++it) oldest_first.push_back(&it->second);
  if (!chain.empty()) mesh = std::make_shared<const core::Mesh>(objects::apply_chain(mesh.get(), oldest_first));
  Cached entry{id, mesh, work};
  remember(entry);
  return entry;
}

core::layout::FileLayout MeshChain::layout(const ObjectId& id) { return resolve_layout(id).layout; }

const MeshChain::ResolvedLayout& MeshChain::resolve_layout(const ObjectId& id) {
  if (layout_cache_ && layout_cache_->id == id) return *layout_cache_;
  std::optional<ObjectId> cur = id;
  for (uint64_t steps = 0; cur; ++steps) {
    if (steps > (1u << 24)) throw objects::CorruptObject("mesh delta chain does not end");
    if (layout_cache_ && layout_cache_->id == *cur) {
      layout_cache_ = ResolvedLayout{id, std::move(layout_cache_->layout), layout_cache_->hops + steps};
      return *layout_cache_;
    }
    std::string bytes = store_.read(*cur, ObjectType::MeshDelta).bytes;
    auto [ref, l] = objects::read_delta_layout(bytes);
    if (ref != objects::LayoutRef::SameAsBase) {
      layout_cache_ =
          ResolvedLayout{id, ref == objects::LayoutRef::Explicit ? std::move(l) : core::layout::FileLayout{}, steps};
      return *layout_cache_;
    }
    cur = objects::read_delta_summary(bytes).base;
  }
  throw objects::CorruptObject("mesh delta takes its layout from a base it does not have");
}

// Every stored layout was verified against its version's mesh when it was stored: Own.
std::string MeshChain::file_bytes(const ObjectId& delta) {
  std::shared_ptr<const core::Mesh> mesh = load(delta);
  return core::write_mesh(*mesh, layout(delta), core::layout::LayoutFit::Own);
}

void MeshChain::write_file(const ObjectId& delta, const core::ByteSink& sink) {
  std::shared_ptr<const core::Mesh> mesh = load(delta);
  core::write_mesh(*mesh, layout(delta), core::layout::LayoutFit::Own, sink);
}

bool MeshChain::same_bytes(const ObjectId& a, const ObjectId& b) {
  if (a == b) return true;
  if (store_.delta_summary(a).result != store_.delta_summary(b).result) return false;
  return layout(a) == layout(b);
}

StoredMesh MeshChain::store(const core::Mesh& mesh, const ObjectId& content, const std::optional<ObjectId>& base,
                            const core::layout::FileLayout& layout) {
  std::shared_ptr<const core::Mesh> parent;
  uint64_t depth = 0, work = 0;
  if (base) {
    Cached c = load_counting(*base);
    parent = c.mesh;
    work = c.work;
    depth = store_.delta_summary(*base).depth;
  }
  objects::MeshDelta d = objects::compute_delta(parent.get(), mesh, base, depth);
  d.result = content;
  if (!layout.empty()) {
    bool same = false;
    if (base) {
      const ResolvedLayout& b = resolve_layout(*base);
      same = b.hops + 1 < kMaxLayoutHops && b.layout == layout;
    }
    d.layout_ref = same ? objects::LayoutRef::SameAsBase : objects::LayoutRef::Explicit;
    if (!same) d.layout = layout;
  }
  size_t encoded = 0;
  const ObjectId id = put_delta(d, encoded);
  work += chain_step_work(d.base, encoded);
  if (keyframe_due(work, elements(mesh), settings_) && !keyframe(id)) write_keyframe(id, mesh);
  return {id, content, d.faces_added, d.faces_deleted};
}

}  // namespace mvcs::vcs
