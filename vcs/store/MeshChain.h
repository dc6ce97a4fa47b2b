// Meshes as chains of deltas, with keyframes (docs/format.md, "Keyframes").
//
// Every stored version of a mesh is a delta object against its base version. load()
// rebuilds a version from the nearest keyframe (the mesh, cached for a delta id in the
// Keyframes table as a delta without base) or from the chain's start in one pass
// (objects/DeltaChain.h), and keeps the last few meshes it built so that walking a
// history in order applies each delta once. A version gets a keyframe when its rebuild work would pass the budget of
// keyframe_due(); keyframes are a cache that gc may rebuild, never the only copy of a
// version.
#pragma once

#include <list>
#include <memory>
#include <optional>
#include <utility>

#include "core/ByteSink.h"
#include "core/Mesh.h"
#include "core/layout/FileLayout.h"
#include "objects/MeshDelta.h"
#include "objects/ObjectId.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/store/StoreSettings.h"

namespace mvcs::vcs {

// What one version adds to the rebuild work of every later version of its chain, in
// elements (faces + vertices) of materializing work, from its delta's base (`base_delta`,
// none for a first version, which costs what a keyframe would) and the size of the
// delta's encoding (ObjectStore::delta() and delta_summary() give it): reading the
// object, decoding it and composing its runs with the chain's (objects/DeltaChain.h),
// none of which touches the whole mesh. Measured by bench/bench_chain.cpp.
uint64_t chain_step_work(const std::optional<objects::ObjectId>& base_delta, size_t encoded_bytes);

// Whether a version of `elements` faces + vertices should get a keyframe, when its chain
// since the last keyframe (or the chain's start) costs `chain_work` (chain_step_work()
// summed over the versions after the keyframe, this one included).
bool keyframe_due(uint64_t chain_work, uint64_t elements, const StoreSettings& settings);

struct StoredMesh {
  objects::ObjectId delta;    // the delta object
  objects::ObjectId content;  // the mesh's content id
  uint64_t faces_added = 0, faces_deleted = 0;
};

class MeshChain {
 public:
  MeshChain(ObjectStore& store, const StoreSettings& settings) : store_(store), settings_(settings) {}

  // The mesh a delta produces, shared with the chain's cache (valid as long as the
  // caller holds it). Raises Error(MissingObject) or CorruptObject. (fsck checks content
  // ids while rebuilding every chain, see ObjectGraph.)
  std::shared_ptr<const core::Mesh> load(const objects::ObjectId& delta);

  // The layout of the file a delta stands for (the empty layout for the canonical
  // writer's), resolved along the chain for deltas that take their base's. Raises
  // Error(MissingObject) or CorruptObject.
  core::layout::FileLayout layout(const objects::ObjectId& delta);

  // The file's bytes: the mesh written as its layout says.
  std::string file_bytes(const objects::ObjectId& delta);
  // The same bytes, handed to `sink` as they are written (core::write_mesh()).
  void write_file(const objects::ObjectId& delta, const core::ByteSink& sink);

  // Whether two stored versions are the same file bytes: the same delta, or the same
  // mesh (content id) written with the same layout. The one rule for "this stored file
  // is that one" (versions of different chains may have different delta ids).
  bool same_bytes(const objects::ObjectId& a, const objects::ObjectId& b);

  // Stores `mesh` (whose content id is `content`) with the layout of its file as a delta
  // against `base` (a delta id, or nullopt for a first version); writes a keyframe when
  // keyframe_due() says so.
  StoredMesh store(const core::Mesh& mesh, const objects::ObjectId& content,
                   const std::optional<objects::ObjectId>& base, const core::layout::FileLayout& layout = {});

  // chain_step_work() summed from the version after the last keyframe (or the chain's
  // start) up to `delta`. Reads summaries only. Raises Error(MissingObject).
  uint64_t chain_work(const objects::ObjectId& delta) const;

  // The id of the object caching a delta's mesh (its keyframe), if one is cached.
  std::optional<objects::ObjectId> keyframe(const objects::ObjectId& delta) const;
  // The mesh a keyframe object holds: a delta without base (what write_keyframe()
  // stores: predicted positions and corner windows, 1.30 MB on the 496k-face ogre), or a
  // snapshot (repositories from before). Raises CorruptObject for anything else.
  core::Mesh keyframe_mesh(const objects::ObjectId& keyframe) const;
  ObjectStore& store() const { return store_; }
  // Caches `mesh`, which the stored `delta` produces, as a keyframe recording the same
  // content id. Verified to read back. Raises Error(MissingObject) for an unknown delta.
  void write_keyframe(const objects::ObjectId& delta, const core::Mesh& mesh);

 private:
  struct Cached {
    objects::ObjectId id;
    std::shared_ptr<const core::Mesh> mesh;
    uint64_t work;  // chain_step_work() summed over the deltas since its last keyframe
  };
  const Cached* cached(const objects::ObjectId& id) const;
  void remember(Cached entry);
  Cached load_counting(const objects::ObjectId& id);
  // Encodes and stores `d`, checking on a second core that the bytes decode back to it
  // (Error(BadInput) if not); their size goes to `encoded_size`.
  objects::ObjectId put_delta(const objects::MeshDelta& d, size_t& encoded_size);

  ObjectStore& store_;
  const StoreSettings& settings_;
  std::list<Cached> cache_;  // most recent first
  // A delta's layout and how many SameAsBase steps led to it.
  struct ResolvedLayout {
    objects::ObjectId id;
    core::layout::FileLayout layout;
    uint64_t hops = 0;
  };
  const ResolvedLayout& resolve_layout(const objects::ObjectId& delta);
  std::optional<ResolvedLayout> layout_cache_;
};

}  // namespace mvcs::vcs
