#include "vcs/store/ObjectStore.h"

#include <algorithm>
#include <future>

#include <zstd.h>

#include "objects/ContentHash.h"
#include "objects/CorruptObject.h"
#include "vcs/base/Error.h"
#include "vcs/store/ZstdFrame.h"

namespace mvcs::vcs {
using objects::CorruptObject;
using objects::ObjectId;
using objects::ObjectType;

namespace {

constexpr uint8_t kValueFormat = 1;
// Refuse frames claiming more than this: a corrupt size must not size an allocation.
constexpr unsigned long long kMaxObject = 1ull << 34;

std::string compress(ObjectType type, std::string_view bytes, int level) {
  std::string out;
  out.push_back(char(kValueFormat));
  out.push_back(char(type));
  append_zstd_frame(out, bytes, level);
  return out;
}

StoredObject decompress(const ObjectId& id, std::string_view value) {
  if (value.size() < 2 || uint8_t(value[0]) != kValueFormat)
    throw CorruptObject("object " + id.hex() + ": unknown storage format");
  auto type = objects::type_from_byte(uint8_t(value[1]));
  if (!type) throw CorruptObject("object " + id.hex() + ": unknown type");
  return StoredObject{*type, inflate_zstd_frame(value.substr(2), kMaxObject, "object " + id.hex())};
}

}  // namespace

ObjectId ObjectStore::put(ObjectType type, std::string_view bytes) {
  ObjectId id = objects::hash_object(type, bytes);
  if (!has(id)) txn_.put(Table::Objects, id.raw(), compress(type, bytes, level_));
  return id;
}

void ObjectStore::put_with_id(const ObjectId& id, ObjectType type, std::string_view bytes) {
  txn_.put(Table::Objects, id.raw(), compress(type, bytes, level_));
}

bool ObjectStore::has(const ObjectId& id) const {
  return txn_.contains(Table::Objects, id.raw()) || pack().contains(id);
}

const ObjectPack& ObjectStore::pack() const {
  std::lock_guard<std::mutex> hold(pack_lock_);
  if (!pack_) pack_ = std::make_unique<ObjectPack>(txn_);
  return *pack_;
}

void ObjectStore::reload_pack() const {
  std::lock_guard<std::mutex> hold(pack_lock_);
  pack_.reset();
}

std::optional<ObjectType> ObjectStore::type_of(const ObjectId& id) const {
  auto v = txn_.get(Table::Objects, id.raw());
  if (!v) return pack().type_of(id);
  if (v->size() < 2) return std::nullopt;
  return objects::type_from_byte(uint8_t((*v)[1]));
}

std::optional<StoredObject> ObjectStore::get(const ObjectId& id) const {
  auto v = txn_.get(Table::Objects, id.raw());
  if (!v) return pack().get(id);
  return decompress(id, *v);
}

void ObjectStore::for_each_id(std::string_view raw_prefix, const std::function<bool(const ObjectId&)>& visit) const {
  std::vector<ObjectId> ids = pack().ids_with_prefix(raw_prefix);
  txn_.scan(Table::Objects, raw_prefix, [&](std::string_view key, std::string_view) {
    ids.push_back(ObjectId::from_raw(key));
    return true;
  });
  std::sort(ids.begin(), ids.end());
  for (const ObjectId& id : ids)
    if (!visit(id)) return;
}

size_t ObjectStore::count() const {
  size_t n = pack().size();
  txn_.scan(Table::Objects, "", [&](std::string_view, std::string_view) {
    ++n;
    return true;
  });
  return n;
}

StoredObject ObjectStore::read(const ObjectId& id, bool verify) const {
  auto o = get(id);
  if (!o) throw Error(ErrorCode::MissingObject, "missing object " + id.hex());
  if (verify && objects::hash_object(o->type, o->bytes) != id)
    throw CorruptObject("object " + id.hex() + ": bytes do not match its id");
  return std::move(*o);
}

StoredObject ObjectStore::read(const ObjectId& id, ObjectType expected, bool verify) const {
  StoredObject o = read(id, verify);
  if (o.type != expected)
    throw CorruptObject("object " + id.hex() + " is a " + std::string(type_name(o.type)) +
                        ", expected a " + std::string(type_name(expected)));
  return o;
}

size_t ObjectStore::stored_size(const ObjectId& id) const {
  auto v = txn_.get(Table::Objects, id.raw());
  return v ? v->size() : pack().stored_size(id);
}

std::string ObjectStore::read_prefix(const ObjectId& id, size_t n, size_t* whole_size) const {
  auto v = txn_.get(Table::Objects, id.raw());
  if (!v) {
    // A packed object is small (kMaxPackedObject): its block is inflated whole anyway.
    auto o = pack().get(id);
    if (!o) throw Error(ErrorCode::MissingObject, "missing object " + id.hex());
    if (whole_size) *whole_size = o->bytes.size();
    return o->bytes.substr(0, n);
  }
  if (v->size() < 2 || uint8_t((*v)[0]) != kValueFormat) throw CorruptObject("object " + id.hex() + ": unknown storage format");
  if (whole_size) {
    unsigned long long size = ZSTD_getFrameContentSize(v->data() + 2, v->size() - 2);
    if (size == ZSTD_CONTENTSIZE_ERROR || size == ZSTD_CONTENTSIZE_UNKNOWN)
      throw CorruptObject("object " + id.hex() + ": does not decompress");
    *whole_size = size_t(size);
  }
  std::string out(n, '\0');
  ZSTD_DCtx* ctx = ZSTD_createDCtx();
  ZSTD_inBuffer in{v->data() + 2, v->size() - 2, 0};
  ZSTD_outBuffer o{out.data(), out.size(), 0};
  // Stop as soon as the output buffer is full or the frame ends.
  while (o.pos < o.size) {
    size_t rc = ZSTD_decompressStream(ctx, &o, &in);
    if (ZSTD_isError(rc)) {
      ZSTD_freeDCtx(ctx);
      throw CorruptObject("object " + id.hex() + ": does not decompress");
    }
    if (rc == 0 || (in.pos == in.size && o.pos < o.size)) break;
  }
  ZSTD_freeDCtx(ctx);
  out.resize(o.pos);
  return out;
}

objects::Commit ObjectStore::commit(const ObjectId& id) const {
  return objects::decode_commit(read(id, ObjectType::Commit).bytes);
}
objects::Tree ObjectStore::tree(const ObjectId& id) const {
  return objects::decode_tree(read(id, ObjectType::Tree).bytes);
}
objects::Tag ObjectStore::tag(const ObjectId& id) const {
  return objects::decode_tag(read(id, ObjectType::Tag).bytes);
}
objects::MeshDelta ObjectStore::delta(const ObjectId& id, size_t* encoded_size) const {
  StoredObject o = read(id, ObjectType::MeshDelta, false);
  if (encoded_size) *encoded_size = o.bytes.size();
  auto matches = [&o, &id] { return objects::hash_object(o.type, o.bytes) == id; };
  // A large delta (a first version, a keyframe) has its hash checked on a second core
  // while it decodes; a mismatch discards what was decoded. A small one is hashed in
  // place: a chain of 200 strokes would otherwise start 200 threads, and on a busy
  // machine each hand-over waits for a time slice (0.2 s of a 0.01 s status).
  constexpr size_t kParallelHashBytes = 1 << 20;
  if (o.bytes.size() < kParallelHashBytes) {
    if (!matches()) throw CorruptObject("object " + id.hex() + ": bytes do not match its id");
    return objects::decode_delta(o.bytes);
  }
  std::future<bool> hashes = std::async(std::launch::async, matches);
  objects::MeshDelta d = objects::decode_delta(o.bytes);
  if (!hashes.get()) throw CorruptObject("object " + id.hex() + ": bytes do not match its id");
  return d;
}
objects::DeltaSummary ObjectStore::delta_summary(const ObjectId& id, size_t* encoded_size) const {
  if (type_of(id) != ObjectType::MeshDelta) read(id, ObjectType::MeshDelta);  // raises the right error
  // The prefix is at most 1 + 32 + 32 + 7 varints; no need to inflate a whole mesh.
  return objects::read_delta_summary(read_prefix(id, 160, encoded_size));
}

}  // namespace mvcs::vcs
