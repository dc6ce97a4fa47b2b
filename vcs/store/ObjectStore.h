// Content-addressed objects on a Transaction: hashing, deduplication, zstd compression.
//
// The stored value of a loose object is: format byte (1), type byte, zstd frame of the
// bytes; gc packs the small ones (vcs/store/ObjectPack.h), and reads find both, loose
// first. put() of bytes already present (loose or packed) writes nothing. Readers decompress and, where asked,
// re-hash (fsck and received objects always do). The store is a view on one transaction
// and lives no longer than it.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "objects/Commit.h"
#include "objects/MeshDelta.h"
#include "objects/ObjectId.h"
#include "objects/ObjectType.h"
#include "objects/Tag.h"
#include "objects/Tree.h"
#include "vcs/store/Backend.h"
#include "vcs/store/ObjectPack.h"

namespace mvcs::vcs {

class ObjectStore {
 public:
  // zstd level for new objects: fast by default; gc recompresses at a high level.
  explicit ObjectStore(Transaction& txn, int level = 3) : txn_(txn), level_(level) {}

  objects::ObjectId put(objects::ObjectType type, std::string_view bytes);
  // Stores with a known id (received objects, recompression). The caller vouches for it.
  void put_with_id(const objects::ObjectId& id, objects::ObjectType type, std::string_view bytes);

  bool has(const objects::ObjectId& id) const;
  std::optional<objects::ObjectType> type_of(const objects::ObjectId& id) const;
  std::optional<StoredObject> get(const objects::ObjectId& id) const;
  // Throws Error(MissingObject) when absent, CorruptObject when undecodable or when the
  // bytes do not hash to `id`: every object that reaches a user (a work file, stdout, a
  // diff) is checked, so a damaged store is never read as a wrong mesh. `verify = false`
  // is for callers that hash the bytes themselves.
  StoredObject read(const objects::ObjectId& id, bool verify = true) const;
  StoredObject read(const objects::ObjectId& id, objects::ObjectType expected, bool verify = true) const;
  size_t stored_size(const objects::ObjectId& id) const;  // bytes kept, 0 if absent
  // The first `n` bytes of an object (fewer if it is shorter), decompressing no more.
  // `whole_size` (if set) receives the size of all the object's bytes.
  std::string read_prefix(const objects::ObjectId& id, size_t n, size_t* whole_size = nullptr) const;

  objects::Commit commit(const objects::ObjectId& id) const;
  objects::Tree tree(const objects::ObjectId& id) const;
  objects::Tag tag(const objects::ObjectId& id) const;
  // `encoded_size` (if set) receives the size of the delta's encoding (uncompressed).
  objects::MeshDelta delta(const objects::ObjectId& id, size_t* encoded_size = nullptr) const;
  objects::DeltaSummary delta_summary(const objects::ObjectId& id, size_t* encoded_size = nullptr) const;

  // Every stored id (loose and packed) whose raw bytes start with `raw_prefix`, in id
  // order, until `visit` returns false.
  void for_each_id(std::string_view raw_prefix, const std::function<bool(const objects::ObjectId&)>& visit) const;
  // Objects stored, loose and packed.
  size_t count() const;
  // The pack as this transaction had it when first read; reload_pack() after writing
  // a new one (vcs/store/ObjectPack.h).
  const ObjectPack& pack() const;
  void reload_pack() const;

  Transaction& transaction() const { return txn_; }

 private:
  Transaction& txn_;
  int level_;
  mutable std::mutex pack_lock_;
  mutable std::unique_ptr<ObjectPack> pack_;
};

}  // namespace mvcs::vcs
