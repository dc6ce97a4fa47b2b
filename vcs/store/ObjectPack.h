// Packed objects: gc's solid blocks of small objects (docs/format.md, "Packs").
//
// Compressed one by one, the small objects of a history (a commit, its tree, a stroke's
// delta) pay for the same bytes over and over: each commit's author, each tree's names,
// each delta's layout. gc writes them instead into blocks of at most kPackBlockBytes
// inflated bytes, each one xz stream (vcs/store/XzStream.h), in the order it is given (history order, so that
// neighbours share most of their bytes), and an index of 8-byte id prefixes: the whole
// ids are inside the blocks, where the commits and trees that name them compress them
// to a few bytes. An object is either loose (Table::Objects) or packed, never both after
// gc; ObjectStore reads both (loose first).
//
// An ObjectPack reads the index of one transaction when constructed and caches the last
// blocks it inflated: it lives no longer than its transaction, and is not valid after a
// PackWriter on that transaction finishes (ObjectStore::reload_pack). Its reads are safe
// from several threads (one lock around the block cache); a block whose bytes do not
// parse raises objects::CorruptObject naming it.
#pragma once

#include <cstdint>
#include <functional>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/ObjectType.h"
#include "vcs/store/Backend.h"

namespace mvcs::vcs {

struct StoredObject {
  objects::ObjectType type;
  std::string bytes;
};

// An object larger than this (inflated) stays loose: it shares little with its
// neighbours, and reading it must not inflate theirs.
inline constexpr size_t kMaxPackedObject = size_t(128) << 10;
// Inflated bytes of a block; one read inflates one block (about 4 ms at this size).
inline constexpr size_t kPackBlockBytes = size_t(256) << 10;

class ObjectPack {
 public:
  // Reads the index; an absent one is an empty pack. Raises CorruptObject if it does not
  // parse, StorageError from the backend.
  explicit ObjectPack(Transaction& txn);

  size_t size() const { return index_.size(); }
  uint64_t generation() const { return generation_; }
  bool contains(const objects::ObjectId& id) const { return locate(id).has_value(); }
  std::optional<StoredObject> get(const objects::ObjectId& id) const;
  std::optional<objects::ObjectType> type_of(const objects::ObjectId& id) const;
  // The compressed bytes the object accounts for: its share of its block's frame.
  size_t stored_size(const objects::ObjectId& id) const;
  // Packed ids whose raw bytes start with `raw_prefix`, in id order.
  std::vector<objects::ObjectId> ids_with_prefix(std::string_view raw_prefix) const;
  // Every packed object in pack order, each block inflated once; `visit` returns false
  // to stop.
  void for_each(const std::function<bool(const objects::ObjectId&, const StoredObject&)>& visit) const;
  // Structural problems: an index entry whose object is not in its block at its place,
  // an id twice, a block that does not inflate or parse. Empty when the pack is sound.
  std::vector<std::string> check() const;
  // Value bytes of the index and blocks, as stored.
  uint64_t stored_bytes() const;

 private:
  struct Entry {
    uint64_t prefix;   // the id's first 8 bytes, big endian
    uint32_t ordinal;  // position in pack order
  };
  struct Block {
    uint32_t number = 0;
    std::string bytes;  // inflated
    size_t frame_bytes = 0;
    struct Object {
      size_t id_at, data_at, size;
      objects::ObjectType type;
    };
    std::vector<Object> objects;
  };
  struct Place {
    uint32_t block, position;
  };

  Place place_of(uint32_t ordinal) const;
  std::optional<Place> locate(const objects::ObjectId& id) const;
  // The inflated block, from the cache or the store. The pointer is valid while `lock_`
  // is held.
  const Block& block(uint32_t number) const;

  Transaction& txn_;
  uint64_t generation_ = 0;
  std::vector<uint32_t> block_starts_;  // first ordinal of each block, then the total
  std::vector<Entry> index_;            // sorted by (prefix, ordinal)
  mutable std::mutex lock_;
  mutable std::list<Block> cache_;  // most recent first
};

// Writes a new generation of the pack from the objects given to add(), then replaces the
// old one: blocks of the old generation stay readable (by an ObjectPack opened before)
// until finish(). Write transactions only; nothing is visible to others before the
// transaction commits, and an abandoned writer leaves the old pack in force (its blocks
// are removed by the next finish()).
class PackWriter {
 public:
  explicit PackWriter(Transaction& txn);
  // Objects in the order they should sit; at most kMaxPackedObject bytes each.
  void add(const objects::ObjectId& id, objects::ObjectType type, std::string_view bytes);
  // Writes the last block and the index, and erases every block of other generations.
  // Returns the number of objects packed.
  size_t finish();

 private:
  void flush();

  Transaction& txn_;
  uint64_t generation_;
  std::string block_;
  uint32_t in_block_ = 0;
  std::vector<uint32_t> counts_;
  std::vector<objects::ObjectId> ids_;
};

}  // namespace mvcs::vcs
