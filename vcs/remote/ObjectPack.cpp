#include "vcs/remote/ObjectPack.h"

#include <zstd.h>

#include <deque>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "objects/Commit.h"
#include "objects/ContentHash.h"
#include "objects/CorruptObject.h"
#include "objects/MeshDelta.h"
#include "objects/MeshSnapshot.h"
#include "objects/Tag.h"
#include "objects/Tree.h"
#include "vcs/base/Error.h"
#include "vcs/store/FlatTree.h"
#include "vcs/store/MeshChain.h"
#include "vcs/store/ObjectGraph.h"
#include "vcs/repo/RepoTransaction.h"

namespace mvcs::vcs {
using objects::ObjectId;
using objects::ObjectType;

namespace {

constexpr std::string_view kMagic = "MVCSPACK";
constexpr std::string_view kTrailer = "MVCSEND!";
constexpr uint8_t kPackVersion = 1;

using IdSet = std::unordered_set<ObjectId, objects::ObjectIdHash>;

// Reads what an object refers to from the store, reading only a delta's prefix.
std::vector<ObjectId> stored_references(const ObjectStore& store, const ObjectId& id) {
  auto type = store.type_of(id);
  if (!type) throw Error(ErrorCode::MissingObject, "missing object " + id.hex());
  std::vector<ObjectId> out;
  if (*type == ObjectType::MeshDelta) {
    if (auto base = store.delta_summary(id).base) out.push_back(*base);
    return out;
  }
  if (*type == ObjectType::Blob || *type == ObjectType::MeshSnapshot) return out;
  StoredObject o = store.read(id);
  for (const auto& [ref, t] : object_references(o.type, o.bytes, false)) out.push_back(ref);
  return out;
}

void put_varint(std::string& out, uint64_t v) {
  while (v >= 0x80) {
    out.push_back(char(uint8_t(v) | 0x80));
    v >>= 7;
  }
  out.push_back(char(v));
}

// Parses the decompressed stream as it grows.
class PackParser {
 public:
  explicit PackParser(const PackLimits& l) : limits_(l) {}
  // Consumes what it can from buf_ after more bytes were appended.
  void feed(std::string_view more, ReceivedPack& pack) {
    buf_.append(more);
    for (;;) {
      if (!header_) {
        if (buf_.size() - pos_ < kMagic.size() + 1) return;
        if (std::string_view(buf_).substr(pos_, kMagic.size()) != kMagic)
          throw Error(ErrorCode::Refused, "protocol error: not a pack stream");
        if (uint8_t(buf_[pos_ + kMagic.size()]) != kPackVersion)
          throw Error(ErrorCode::Refused, "protocol error: pack version " +
                                              std::to_string(uint8_t(buf_[pos_ + kMagic.size()])) + " is not supported");
        size_t p = pos_ + kMagic.size() + 1;
        auto n = varint(p);
        if (!n) return;
        if (*n > limits_.max_objects)
          throw Error(ErrorCode::Refused, "transfer rejected: " + std::to_string(*n) + " objects is over the limit");
        count_ = *n;
        pos_ = p;
        header_ = true;
        pack.objects.reserve(size_t(std::min<uint64_t>(count_, 1 << 20)));
        continue;
      }
      if (pack.objects.size() == count_) {
        if (buf_.size() - pos_ < kTrailer.size()) return;
        if (std::string_view(buf_).substr(pos_, kTrailer.size()) != kTrailer)
          throw Error(ErrorCode::Refused, "protocol error: pack does not end where its header says");
        pos_ += kTrailer.size();
        done_ = true;
        if (pos_ != buf_.size()) throw Error(ErrorCode::Refused, "protocol error: bytes after the pack's end");
        return;
      }
      size_t p = pos_;
      if (buf_.size() - p < 1 + ObjectId::kSize) return;
      auto type = objects::type_from_byte(uint8_t(buf_[p]));
      if (!type) throw Error(ErrorCode::Refused, "transfer rejected: an object of unknown type");
      ObjectId id = ObjectId::from_raw(std::string_view(buf_).substr(p + 1, ObjectId::kSize));
      p += 1 + ObjectId::kSize;
      auto len = varint(p);
      if (!len) return;
      total_ += *len;
      if (*len > limits_.max_bytes || total_ > limits_.max_bytes)
        throw Error(ErrorCode::Refused, "transfer rejected: the pack is over the size limit of " +
                                            std::to_string(limits_.max_bytes) + " bytes");
      total_ -= *len;
      if (buf_.size() - p < *len) return;
      total_ += *len;
      pack.objects.push_back({id, *type, buf_.substr(p, size_t(*len))});
      pos_ = p + size_t(*len);
      // Drop what was parsed so the buffer holds at most one partial object.
      if (pos_ > (size_t(1) << 22)) {
        buf_.erase(0, pos_);
        pos_ = 0;
      }
    }
  }
  bool done() const { return done_; }
  uint64_t count() const { return count_; }
  uint64_t raw() const { return total_; }

 private:
  std::optional<uint64_t> varint(size_t& p) const {
    uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (p >= buf_.size()) return std::nullopt;
      uint8_t b = uint8_t(buf_[p++]);
      v |= uint64_t(b & 0x7F) << shift;
      if (!(b & 0x80)) return v;
    }
    throw Error(ErrorCode::Refused, "protocol error: bad number in the pack");
  }
  const PackLimits& limits_;
  std::string buf_;
  size_t pos_ = 0;
  bool header_ = false, done_ = false;
  uint64_t count_ = 0, total_ = 0;
};

}  // namespace

std::vector<ObjectId> objects_to_send(const ObjectStore& store, const std::vector<ObjectId>& wants,
                                      const std::vector<ObjectId>& haves) {
  IdSet known;
  std::vector<ObjectId> stack;
  for (const auto& h : haves)
    if (store.has(h)) stack.push_back(h);
  while (!stack.empty()) {
    ObjectId id = stack.back();
    stack.pop_back();
    if (!known.insert(id).second) continue;
    // A have whose closure is incomplete here is only a weaker hint, not an error.
    if (!store.has(id)) continue;
    for (const auto& r : stored_references(store, id)) stack.push_back(r);
  }
  std::vector<ObjectId> out;
  IdSet seen;
  stack = wants;
  while (!stack.empty()) {
    ObjectId id = stack.back();
    stack.pop_back();
    if (known.count(id) || !seen.insert(id).second) continue;
    out.push_back(id);
    for (const auto& r : stored_references(store, id)) stack.push_back(r);
  }
  return out;
}

PackStats send_pack(const ObjectStore& store, const std::vector<ObjectId>& ids, Channel& channel, Progress* progress,
                    int level) {
  PackStats st;
  ZSTD_CCtx* cctx = ZSTD_createCCtx();
  if (!cctx) throw std::bad_alloc();
  std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> guard(cctx, ZSTD_freeCCtx);
  ZSTD_CCtx_setParameter(cctx, ZSTD_c_compressionLevel, level);
  std::string out(ZSTD_CStreamOutSize(), '\0');
  std::string pending;  // compressed bytes not yet framed
  auto pump = [&](std::string_view in, ZSTD_EndDirective mode) {
    ZSTD_inBuffer ib{in.data(), in.size(), 0};
    for (;;) {
      ZSTD_outBuffer ob{out.data(), out.size(), 0};
      size_t rc = ZSTD_compressStream2(cctx, &ob, &ib, mode);
      if (ZSTD_isError(rc)) throw StorageError(std::string("zstd: ") + ZSTD_getErrorName(rc));
      pending.append(out.data(), ob.pos);
      st.wire_bytes += ob.pos;
      while (pending.size() >= 64 * 1024) {
        write_pack_piece(channel, std::string_view(pending).substr(0, 64 * 1024));
        pending.erase(0, 64 * 1024);
      }
      bool finished = mode == ZSTD_e_end ? rc == 0 : ib.pos == ib.size;
      if (finished) break;
    }
  };
  ProgressScope bar(progress, "Writing objects", ids.size());
  std::string head(kMagic);
  head.push_back(char(kPackVersion));
  put_varint(head, ids.size());
  pump(head, ZSTD_e_continue);
  for (const auto& id : ids) {
    StoredObject o = store.read(id);
    std::string h;
    h.push_back(char(o.type));
    h.append(id.raw());
    put_varint(h, o.bytes.size());
    pump(h, ZSTD_e_continue);
    pump(o.bytes, ZSTD_e_continue);
    st.raw_bytes += o.bytes.size();
    bar.advance(++st.objects);
    bar.bytes(st.wire_bytes);
  }
  pump(kTrailer, ZSTD_e_end);
  if (!pending.empty()) write_pack_piece(channel, pending);
  write_flush(channel);
  bar.bytes(st.wire_bytes);
  return st;
}

ReceivedPack receive_pack(Channel& channel, const PackLimits& limits, Progress* progress) {
  ReceivedPack pack;
  PackParser parser(limits);
  ZSTD_DCtx* dctx = ZSTD_createDCtx();
  if (!dctx) throw std::bad_alloc();
  std::unique_ptr<ZSTD_DCtx, size_t (*)(ZSTD_DCtx*)> guard(dctx, ZSTD_freeDCtx);
  ZSTD_DCtx_setParameter(dctx, ZSTD_d_windowLogMax, 27);
  std::string out(ZSTD_DStreamOutSize(), '\0');
  std::optional<ProgressScope> bar;  // started once the header says how many objects
  size_t last_rc = 1;
  for (;;) {
    Frame f = read_frame(channel, kMaxPackFrame);
    if (f.flush()) break;
    if (f.kind != 'P') throw Error(ErrorCode::Refused, "protocol error: expected pack data");
    pack.stats.wire_bytes += f.payload.size();
    ZSTD_inBuffer ib{f.payload.data(), f.payload.size(), 0};
    while (ib.pos < ib.size) {
      ZSTD_outBuffer ob{out.data(), out.size(), 0};
      last_rc = ZSTD_decompressStream(dctx, &ob, &ib);
      if (ZSTD_isError(last_rc))
        throw Error(ErrorCode::Refused, std::string("transfer rejected: the pack does not decompress: ") +
                                            ZSTD_getErrorName(last_rc));
      parser.feed(std::string_view(out.data(), ob.pos), pack);
      if (last_rc == 0 && ib.pos < ib.size) throw Error(ErrorCode::Refused, "protocol error: bytes after the pack");
    }
    // Flush whatever the decoder still holds for this input.
    for (;;) {
      ZSTD_inBuffer empty{nullptr, 0, 0};
      ZSTD_outBuffer ob{out.data(), out.size(), 0};
      size_t rc = ZSTD_decompressStream(dctx, &ob, &empty);
      if (ZSTD_isError(rc)) throw Error(ErrorCode::Refused, "transfer rejected: the pack does not decompress");
      parser.feed(std::string_view(out.data(), ob.pos), pack);
      if (ob.pos < ob.size) break;
    }
    if (!bar && parser.count()) bar.emplace(progress, "Receiving objects", parser.count());
    if (bar) {
      bar->advance(pack.objects.size());
      bar->bytes(pack.stats.wire_bytes);
    }
  }
  if (!parser.done() || last_rc != 0)
    throw Error(ErrorCode::Refused, "protocol error: the pack stream ended early (" + std::to_string(pack.objects.size()) +
                                        " of " + std::to_string(parser.count()) + " objects)");
  pack.stats.objects = pack.objects.size();
  pack.stats.raw_bytes = parser.raw();
  return pack;
}

StoredPack check_and_store_pack(RepoTransaction& t, const StoreSettings& settings, const ReceivedPack& pack,
                                const std::vector<ObjectId>& tips, Progress* progress) {
  auto reject = [](const std::string& why) { return Error(ErrorCode::Refused, "transfer rejected: " + why); };
  StoredPack r;
  std::unordered_map<ObjectId, size_t, objects::ObjectIdHash> in_pack;
  for (size_t i = 0; i < pack.objects.size(); ++i) in_pack.emplace(pack.objects[i].id, i);
  auto type_here = [&](const ObjectId& id) -> std::optional<ObjectType> {
    auto it = in_pack.find(id);
    if (it != in_pack.end()) return pack.objects[it->second].type;
    return t.store.type_of(id);
  };
  auto delta_result = [&](const ObjectId& id) {
    auto it = in_pack.find(id);
    if (it != in_pack.end()) return objects::read_delta_summary(pack.objects[it->second].bytes).result;
    return t.store.delta_summary(id).result;
  };

  // Every object: its hash, its encoding, what it refers to.
  {
    ProgressScope bar(progress, "Checking objects", pack.objects.size());
    size_t done = 0;
    for (const auto& o : pack.objects) {
      if (objects::hash_object(o.type, o.bytes) != o.id)
        throw reject(std::string(type_name(o.type)) + " " + o.id.hex() + ": its bytes do not match its id");
      std::vector<std::pair<ObjectId, ObjectType>> refs;
      try {
        refs = object_references(o.type, o.bytes, true);
      } catch (const objects::CorruptObject& e) {
        throw reject(std::string(type_name(o.type)) + " " + o.id.hex() + " does not decode: " + e.what());
      }
      for (const auto& [ref, want] : refs) {
        auto have = type_here(ref);
        if (!have)
          throw reject(std::string(type_name(o.type)) + " " + o.id.hex() + " refers to " +
                       std::string(type_name(want)) + " " + ref.hex() + ", which is neither in the transfer nor here");
        if (*have != want)
          throw reject(std::string(type_name(o.type)) + " " + o.id.hex() + " refers to " + ref.hex() + " as a " +
                       std::string(type_name(want)) + ", but it is a " + std::string(type_name(*have)));
      }
      if (o.type == ObjectType::Tree)
        for (const auto& e : objects::decode_tree(o.bytes).entries)
          if (e.kind == objects::EntryKind::Mesh && delta_result(e.id) != e.content)
            throw reject("tree " + o.id.hex() + " entry " + e.name + " claims content its mesh delta does not record");
      bar.advance(++done);
    }
  }
  for (const auto& tip : tips)
    if (!type_here(tip)) throw reject("ref target " + tip.hex() + " is neither in the transfer nor here");

  std::vector<ObjectId> new_deltas;
  for (const auto& o : pack.objects) {
    if (t.store.has(o.id)) continue;
    t.store.put_with_id(o.id, o.type, o.bytes);
    ++r.new_objects;
    if (o.type == ObjectType::MeshDelta) new_deltas.push_back(o.id);
  }
  // Every new commit can be checked out: no path longer than a reader takes.
  PathLengths lengths;
  for (const auto& o : pack.objects) {
    if (o.type != ObjectType::Commit) continue;
    try {
      longest_path(t.store, objects::decode_commit(o.bytes).tree, lengths);
    } catch (const objects::CorruptObject& e) {
      throw reject("commit " + o.id.hex() + ": " + e.what());
    }
  }

  // New mesh versions: rebuild each (bases first), compare with the content it records,
  // and place keyframes as local commits would.
  std::map<ObjectId, std::vector<ObjectId>> children;
  std::vector<ObjectId> roots;
  std::unordered_map<ObjectId, std::optional<ObjectId>, objects::ObjectIdHash> base_of;
  IdSet fresh(new_deltas.begin(), new_deltas.end());
  for (const auto& id : new_deltas) {
    auto s = objects::read_delta_summary(pack.objects[in_pack.at(id)].bytes);
    base_of[id] = s.base;
    if (s.base && fresh.count(*s.base)) children[*s.base].push_back(id);
    else roots.push_back(id);
  }
  std::unordered_map<ObjectId, uint64_t, objects::ObjectIdHash> work;
  ProgressScope bar(progress, "Rebuilding meshes", new_deltas.size());
  size_t done = 0;
  std::vector<ObjectId> stack(roots.rbegin(), roots.rend());
  while (!stack.empty()) {
    ObjectId id = stack.back();
    stack.pop_back();
    std::shared_ptr<const core::Mesh> mesh;
    try {
      mesh = t.chain.load(id);
    } catch (const std::exception& e) {
      throw reject("mesh delta " + id.hex() + " does not apply: " + e.what());
    }
    if (objects::mesh_content_id(*mesh) != delta_result(id))
      throw reject("mesh delta " + id.hex() + " does not rebuild the content it records");
    uint64_t elements = mesh->face_count() + mesh->vertex_count();
    uint64_t w = elements;
    if (auto base = base_of[id]) {
      auto it = work.find(*base);
      if (it != work.end()) {
        w += it->second;
      } else if (!t.chain.keyframe(*base)) {
        // An old base: count the versions back to its keyframe (or the chain's start).
        uint64_t steps = 1;
        std::optional<ObjectId> cur = t.store.delta_summary(*base).base;
        while (cur && !t.chain.keyframe(*cur) && steps < 4096) {
          ++steps;
          cur = t.store.delta_summary(*cur).base;
        }
        w += steps * elements;
      }
    }
    if (keyframe_due(w, elements, settings)) {
      if (!t.chain.keyframe(id)) {
        t.chain.write_keyframe(id, *mesh);
        ++r.keyframes;
      }
      w = 0;
    }
    work[id] = w;
    bar.advance(++done);
    auto it = children.find(id);
    if (it != children.end())
      for (auto c = it->second.rbegin(); c != it->second.rend(); ++c) stack.push_back(*c);
  }
  return r;
}

}  // namespace mvcs::vcs
