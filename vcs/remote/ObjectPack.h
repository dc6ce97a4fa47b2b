// The objects of a transfer: which to send, the pack stream that carries them, and the
// receiver's checks before anything is stored (docs/protocol.md, "Pack").
//
// A pack is one zstd stream (carried in 'P' frames, ended by a flush) of
//   "MVCSPACK" version(u8 = 1) count(varint)
//   count x { type(u8) id(32 raw bytes) length(varint) bytes }
//   "MVCSEND!"
// where bytes are an object's canonical bytes (StoredObject::bytes): a mesh version
// travels as the face-hash delta it is stored as, never as the whole mesh. Keyframes are
// a local cache and never travel; the receiver places its own.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "objects/ObjectId.h"
#include "objects/ObjectType.h"
#include "vcs/remote/Channel.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct RepoTransaction;

// Objects reachable from `wants` that are not reachable from those `haves` the store
// holds, in walk order. Walking stops at every object reachable from a have. Raises
// Error(MissingObject) when the store lacks something a want reaches.
std::vector<objects::ObjectId> objects_to_send(const ObjectStore& store, const std::vector<objects::ObjectId>& wants,
                                               const std::vector<objects::ObjectId>& haves);

struct PackStats {
  uint64_t objects = 0;
  uint64_t raw_bytes = 0;   // object bytes before the stream's compression
  uint64_t wire_bytes = 0;  // compressed pack bytes (frame headers not counted)
};

// Streams `ids` from `store` as 'P' frames followed by a flush.
PackStats send_pack(const ObjectStore& store, const std::vector<objects::ObjectId>& ids, Channel& channel,
                    Progress* progress = nullptr, int level = 3);

// What a receiver accepts. Each object's size is declared before its bytes, and a pack
// whose declarations pass max_bytes is refused before the bytes are inflated; nothing is
// inflated more than one decoder chunk (128 KiB) past what the pack declares (a
// decompression bomb is cut off, not expanded), and the memory a received pack takes is
// about what it declares.
struct PackLimits {
  uint64_t max_bytes = uint64_t(8) << 30;  // object bytes after decompression (clients: transfer.maxpackmb)
  uint64_t max_objects = uint64_t(1) << 26;
};

struct ReceivedObject {
  objects::ObjectId id;
  objects::ObjectType type;
  std::string bytes;
};

struct ReceivedPack {
  std::vector<ReceivedObject> objects;
  PackStats stats;
};

// Reads one pack (through its flush). Raises Error(Refused) on a malformed or truncated
// stream or one over `limits`. Nothing is checked against any store yet.
ReceivedPack receive_pack(Channel& channel, const PackLimits& limits, Progress* progress = nullptr);

// Checks a received pack against the transaction's store, then stores it there:
// every object's bytes hash to its id and decode; everything each one references (tree,
// parents, entries, tagged object, delta base) is in the pack or the store, with the
// right type; tree entries claim the content their delta records; every new mesh
// version rebuilds to the content it records. Keyframes are placed for new versions
// where keyframe_due() says so. `tips` (the ref values about to be set) must be present
// afterwards. Raises Error(Refused) "transfer rejected: ..." on the first problem; the
// caller then discards the transaction, so nothing changes.
struct StoredPack {
  size_t new_objects = 0, keyframes = 0;
};
StoredPack check_and_store_pack(RepoTransaction& t, const StoreSettings& settings, const ReceivedPack& pack,
                                const std::vector<objects::ObjectId>& tips, Progress* progress = nullptr);


}  // namespace mvcs::vcs
