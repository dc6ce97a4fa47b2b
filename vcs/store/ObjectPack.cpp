#include "vcs/store/ObjectPack.h"

#include <algorithm>

#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/CorruptObject.h"
#include "vcs/store/XzStream.h"

namespace mvcs::vcs {
using objects::CorruptObject;
using objects::ObjectId;
using objects::ObjectType;

namespace {

constexpr uint8_t kPackFormat = 1;
const std::string kIndexKey = "i";
// A block claiming more than this is corrupt: the writer makes them kPackBlockBytes.
constexpr unsigned long long kMaxBlockBytes = 16ull << 20;
constexpr size_t kCachedBlocks = 4;

uint64_t prefix_of(std::string_view raw) {
  uint64_t p = 0;
  for (size_t i = 0; i < 8; ++i) p = (p << 8) | uint8_t(raw[i]);
  return p;
}

void put_be(std::string& out, uint64_t v, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(char(uint8_t(v >> (8 * i))));
}

std::string block_key(uint64_t generation, uint32_t number) {
  std::string k = "b";
  put_be(k, generation, 8);
  put_be(k, number, 4);
  return k;
}

std::string block_name(uint32_t number) { return "pack block " + std::to_string(number); }

}  // namespace

ObjectPack::ObjectPack(Transaction& txn) : txn_(txn) {
  block_starts_.push_back(0);
  auto v = txn_.get(Table::Packs, kIndexKey);
  if (!v) return;
  objects::ByteReader r(*v, "pack index");
  if (r.u8() != kPackFormat) r.fail("unknown pack format");
  generation_ = r.varint();
  uint64_t blocks = r.count(v->size());
  for (uint64_t b = 0; b < blocks; ++b) {
    uint64_t n = r.count(uint64_t(1) << 31);
    if (block_starts_.back() + n >= (uint64_t(1) << 31)) r.fail("too many objects");
    block_starts_.push_back(uint32_t(block_starts_.back() + n));
  }
  const uint32_t total = block_starts_.back();
  if (total > v->size() / 9) r.fail("more objects than the index holds");
  index_.reserve(total);
  for (uint32_t i = 0; i < total; ++i) {
    uint64_t prefix = prefix_of(r.view(8));
    uint64_t ordinal = r.varint();
    if (ordinal >= total) r.fail("an entry past the last object");
    index_.push_back({prefix, uint32_t(ordinal)});
  }
  r.expect_done();
  if (!std::is_sorted(index_.begin(), index_.end(), [](const Entry& a, const Entry& b) {
        return a.prefix != b.prefix ? a.prefix < b.prefix : a.ordinal < b.ordinal;
      }))
    throw CorruptObject("pack index: entries out of order");
}

ObjectPack::Place ObjectPack::place_of(uint32_t ordinal) const {
  auto it = std::upper_bound(block_starts_.begin(), block_starts_.end(), ordinal);
  uint32_t b = uint32_t(it - block_starts_.begin()) - 1;
  return {b, ordinal - block_starts_[b]};
}

const ObjectPack::Block& ObjectPack::block(uint32_t number) const {
  for (auto it = cache_.begin(); it != cache_.end(); ++it)
    if (it->number == number) {
      cache_.splice(cache_.begin(), cache_, it);
      return cache_.front();
    }
  const std::string what = block_name(number);
  auto v = txn_.get(Table::Packs, block_key(generation_, number));
  if (!v) throw CorruptObject(what + " is missing");
  objects::ByteReader head(*v, what);
  if (head.u8() != kPackFormat) throw CorruptObject(what + ": unknown pack format");
  const uint64_t size = head.varint();
  if (size > kMaxBlockBytes) throw CorruptObject(what + ": claims " + std::to_string(size) + " bytes");
  Block b;
  b.number = number;
  b.frame_bytes = v->size();
  b.bytes = inflate_xz_stream(head.view(head.remaining()), size, what);

  objects::ByteReader r(b.bytes, what);
  const uint32_t expected = block_starts_[number + 1] - block_starts_[number];
  while (!r.done()) {
    Block::Object o;
    o.id_at = b.bytes.size() - r.remaining();
    r.view(ObjectId::kSize);
    auto type = objects::type_from_byte(r.u8());
    if (!type) r.fail("an object of unknown type");
    o.type = *type;
    o.size = r.count(r.remaining());
    o.data_at = b.bytes.size() - r.remaining();
    r.view(o.size);
    b.objects.push_back(o);
  }
  if (b.objects.size() != expected)
    throw CorruptObject(what + ": holds " + std::to_string(b.objects.size()) + " objects, the index says " +
                        std::to_string(expected));
  cache_.push_front(std::move(b));
  if (cache_.size() > kCachedBlocks) cache_.pop_back();
  return cache_.front();
}

std::optional<ObjectPack::Place> ObjectPack::locate(const ObjectId& id) const {
  const uint64_t p = prefix_of(id.raw());
  auto it = std::lower_bound(index_.begin(), index_.end(), p, [](const Entry& e, uint64_t v) { return e.prefix < v; });
  std::lock_guard<std::mutex> hold(lock_);
  for (; it != index_.end() && it->prefix == p; ++it) {
    Place at = place_of(it->ordinal);
    const Block& b = block(at.block);
    if (std::string_view(b.bytes).substr(b.objects[at.position].id_at, ObjectId::kSize) == id.raw()) return at;
  }
  return std::nullopt;
}

std::optional<StoredObject> ObjectPack::get(const ObjectId& id) const {
  auto at = locate(id);
  if (!at) return std::nullopt;
  std::lock_guard<std::mutex> hold(lock_);
  const Block& b = block(at->block);
  const auto& o = b.objects[at->position];
  return StoredObject{o.type, b.bytes.substr(o.data_at, o.size)};
}

std::optional<ObjectType> ObjectPack::type_of(const ObjectId& id) const {
  auto at = locate(id);
  if (!at) return std::nullopt;
  std::lock_guard<std::mutex> hold(lock_);
  return block(at->block).objects[at->position].type;
}

size_t ObjectPack::stored_size(const ObjectId& id) const {
  auto at = locate(id);
  if (!at) return 0;
  std::lock_guard<std::mutex> hold(lock_);
  const Block& b = block(at->block);
  const auto& o = b.objects[at->position];
  return size_t(double(b.frame_bytes) * double(o.data_at + o.size - o.id_at) / double(std::max<size_t>(1, b.bytes.size())));
}

std::vector<ObjectId> ObjectPack::ids_with_prefix(std::string_view raw_prefix) const {
  std::vector<ObjectId> out;
  std::string lo(raw_prefix.substr(0, 8));
  lo.resize(8, '\0');
  const uint64_t p = prefix_of(lo);
  const uint64_t span = raw_prefix.size() >= 8 ? 0 : (~uint64_t(0) >> (8 * raw_prefix.size()));
  auto it = std::lower_bound(index_.begin(), index_.end(), p, [](const Entry& e, uint64_t v) { return e.prefix < v; });
  std::lock_guard<std::mutex> hold(lock_);
  for (; it != index_.end() && it->prefix - p <= span; ++it) {
    Place at = place_of(it->ordinal);
    const Block& b = block(at.block);
    auto raw = std::string_view(b.bytes).substr(b.objects[at.position].id_at, ObjectId::kSize);
    if (raw.substr(0, raw_prefix.size()) == raw_prefix) out.push_back(ObjectId::from_raw(raw));
  }
  std::sort(out.begin(), out.end());
  return out;
}

void ObjectPack::for_each(const std::function<bool(const ObjectId&, const StoredObject&)>& visit) const {
  for (uint32_t n = 0; n + 1 < block_starts_.size(); ++n) {
    std::vector<std::pair<ObjectId, StoredObject>> objects;
    {
      std::lock_guard<std::mutex> hold(lock_);
      const Block& b = block(n);
      for (const auto& o : b.objects)
        objects.emplace_back(ObjectId::from_raw(std::string_view(b.bytes).substr(o.id_at, ObjectId::kSize)),
                             StoredObject{o.type, b.bytes.substr(o.data_at, o.size)});
    }
    for (const auto& [id, o] : objects)
      if (!visit(id, o)) return;
  }
}

std::vector<std::string> ObjectPack::check() const {
  std::vector<std::string> problems;
  std::vector<ObjectId> seen;
  for (uint32_t n = 0; n + 1 < block_starts_.size(); ++n) {
    try {
      std::lock_guard<std::mutex> hold(lock_);
      const Block& b = block(n);
      for (const auto& o : b.objects) seen.push_back(ObjectId::from_raw(std::string_view(b.bytes).substr(o.id_at, ObjectId::kSize)));
    } catch (const CorruptObject& e) {
      problems.push_back(e.what());
      return problems;
    }
  }
  // Each index entry must name the object at its ordinal, and each object be named once.
  std::vector<bool> named(seen.size(), false);
  for (const Entry& e : index_) {
    if (prefix_of(seen[e.ordinal].raw()) != e.prefix)
      problems.push_back("pack index: entry " + std::to_string(e.ordinal) + " does not name object " +
                         seen[e.ordinal].hex());
    else if (named[e.ordinal])
      problems.push_back("pack index: object " + seen[e.ordinal].hex() + " is listed twice");
    named[e.ordinal] = true;
  }
  std::vector<ObjectId> sorted = seen;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] == sorted[i - 1]) problems.push_back("pack: object " + sorted[i].hex() + " is packed twice");
  return problems;
}

uint64_t ObjectPack::stored_bytes() const {
  uint64_t bytes = 0;
  txn_.scan(Table::Packs, "", [&](std::string_view, std::string_view value) {
    bytes += value.size();
    return true;
  });
  return bytes;
}

PackWriter::PackWriter(Transaction& txn) : txn_(txn) {
  generation_ = ObjectPack(txn).generation() + 1;
}

void PackWriter::add(const ObjectId& id, ObjectType type, std::string_view bytes) {
  if (!block_.empty() && block_.size() + bytes.size() + 48 > kPackBlockBytes) flush();
  objects::ByteWriter w;
  w.id(id);
  w.u8(uint8_t(type));
  w.varint(bytes.size());
  block_ += w.bytes();
  block_.append(bytes);
  ids_.push_back(id);
  ++in_block_;
}

void PackWriter::flush() {
  if (in_block_ == 0) return;
  objects::ByteWriter w;
  w.u8(kPackFormat);
  w.varint(block_.size());
  append_xz_stream(w.bytes(), block_);
  const std::string& value = w.bytes();
  txn_.put(Table::Packs, block_key(generation_, uint32_t(counts_.size())), value);
  counts_.push_back(in_block_);
  in_block_ = 0;
  block_.clear();
}

size_t PackWriter::finish() {
  flush();
  std::vector<std::pair<uint64_t, uint32_t>> entries;
  entries.reserve(ids_.size());
  for (uint32_t i = 0; i < ids_.size(); ++i) entries.emplace_back(prefix_of(ids_[i].raw()), i);
  std::sort(entries.begin(), entries.end());
  objects::ByteWriter w;
  w.u8(kPackFormat);
  w.varint(generation_);
  w.varint(counts_.size());
  for (uint32_t c : counts_) w.varint(c);
  for (const auto& [prefix, ordinal] : entries) {
    std::string p;
    put_be(p, prefix, 8);
    w.raw(p);
    w.varint(ordinal);
  }
  std::vector<std::string> stale;
  const std::string mine = block_key(generation_, 0).substr(0, 9);
  txn_.scan(Table::Packs, "b", [&](std::string_view key, std::string_view) {
    if (key.substr(0, 9) != mine) stale.emplace_back(key);
    return true;
  });
  for (const auto& k : stale) txn_.erase(Table::Packs, k);
  if (ids_.empty()) txn_.erase(Table::Packs, kIndexKey);
  else txn_.put(Table::Packs, kIndexKey, w.bytes());
  return ids_.size();
}

}  // namespace mvcs::vcs
