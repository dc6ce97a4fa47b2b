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

// Parses the decompressed stream as it grows, taking from each piece only what the pack
// has declared so far (room()): a stream that inflates past its declarations is refused
// there, not inflated further. An object's bytes go straight into its own buffer, so the
// memory a pack takes is what it declares, not a multiple of it.
class PackParser {
 public:
  explicit PackParser(const PackLimits& l) : limits_(l) {}

  // Bytes the parser can take now: the rest of the object being read, or the next
  // header's fixed part, then its varint a byte at a time (a header never takes a byte
  // of what follows it).
  size_t room() const {
    if (in_body_) return size_t(body_left_);
    if (done_) return 0;
    size_t fixed = !header_ ? kMagic.size() + 1 : count_done() ? kTrailer.size() : 1 + ObjectId::kSize;
    return buf_.size() < fixed ? fixed - buf_.size() : 1;
  }

  // Consumes `more` (at most room() bytes).
  void feed(std::string_view more, ReceivedPack& pack) {
    while (!more.empty()) {
      if (in_body_) {
        size_t n = size_t(std::min<uint64_t>(body_left_, more.size()));
        append_body(more.substr(0, n));
        more.remove_prefix(n);
        if (body_left_ == 0) finish_object(pack);
        continue;
      }
      if (done_) throw Error(ErrorCode::Refused, "protocol error: bytes after the pack's end");
      size_t n = std::min(more.size(), room());
      if (n == 0) throw Error(ErrorCode::Refused, "protocol error: a header longer than it can be");
      buf_.append(more.substr(0, n));
      more.remove_prefix(n);
      parse_header(pack);
    }
  }
  bool done() const { return done_; }
  uint64_t count() const { return count_; }
  uint64_t raw() const { return total_; }

 private:
  bool count_done() const { return objects_ == count_; }

  // Parses what buf_ holds: the pack header, an object's header, or the trailer.
  void parse_header(ReceivedPack& pack) {
    size_t p = 0;
    if (!header_) {
      if (buf_.size() < kMagic.size() + 1) return;
      if (std::string_view(buf_).substr(0, kMagic.size()) != kMagic)
        throw Error(ErrorCode::Refused, "protocol error: not a pack stream");
      if (uint8_t(buf_[kMagic.size()]) != kPackVersion)
        throw Error(ErrorCode::Refused, "protocol error: pack version " +
                                            std::to_string(uint8_t(buf_[kMagic.size()])) + " is not supported");
      p = kMagic.size() + 1;
      auto n = varint(p);
      if (!n) return;
      if (*n > limits_.max_objects)
        throw Error(ErrorCode::Refused, "transfer rejected: " + std::to_string(*n) + " objects is over the limit");
      count_ = *n;
      header_ = true;
      pack.objects.reserve(size_t(std::min<uint64_t>(count_, 1 << 20)));
    } else if (count_done()) {
      if (buf_.size() < kTrailer.size()) return;
      if (buf_ != kTrailer) throw Error(ErrorCode::Refused, "protocol error: pack does not end where its header says");
      done_ = true;
      p = buf_.size();
    } else {
      if (buf_.size() < 1 + ObjectId::kSize) return;
      auto type = objects::type_from_byte(uint8_t(buf_[0]));
      if (!type) throw Error(ErrorCode::Refused, "transfer rejected: an object of unknown type");
      p = 1 + ObjectId::kSize;
      auto len = varint(p);
      if (!len) return;
      if (*len > limits_.max_bytes || total_ + *len > limits_.max_bytes)
        throw Error(ErrorCode::Refused, "transfer rejected: the pack is over the size limit of " +
                                            std::to_string(limits_.max_bytes) + " bytes");
      total_ += *len;
      current_ = {ObjectId::from_raw(std::string_view(buf_).substr(1, ObjectId::kSize)), *type, {}};
      body_left_ = *len;
      in_body_ = true;
    }
    if (p != buf_.size()) throw Error(ErrorCode::Refused, "protocol error: a malformed header");
    buf_.clear();
    if (in_body_ && body_left_ == 0) finish_object(pack);
  }

  void append_body(std::string_view bytes) {
    std::string& b = current_.bytes;
    if (b.capacity() - b.size() < bytes.size()) {
      // Grow towards the declared size without passing it.
      uint64_t need = b.size() + body_left_;
      b.reserve(size_t(std::min<uint64_t>(need, std::max<uint64_t>(b.capacity() * 2, uint64_t(1) << 20))));
    }
    b.append(bytes);
    body_left_ -= bytes.size();
  }

  void finish_object(ReceivedPack& pack) {
    pack.objects.push_back(std::move(current_));
    current_ = {};
    in_body_ = false;
    ++objects_;
  }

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
  std::string buf_;  // a header being read (never object bytes)
  ReceivedObject current_;
  bool header_ = false, done_ = false, in_body_ = false;
  uint64_t count_ = 0, objects_ = 0, total_ = 0, body_left_ = 0;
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
  // Inflates one output chunk from `ib` and hands it to the parser, which refuses what
  // passes the pack's declarations: nothing is inflated more than a chunk past them.
  // Returns whether the chunk was full (the decoder may hold more).
  auto inflate = [&](ZSTD_inBuffer& ib) {
    ZSTD_outBuffer ob{out.data(), out.size(), 0};
    size_t in_before = ib.pos;
    size_t rc = ZSTD_decompressStream(dctx, &ob, &ib);
    if (ZSTD_isError(rc))
      throw Error(ErrorCode::Refused, std::string("transfer rejected: the pack does not decompress: ") +
                                          ZSTD_getErrorName(rc));
    // A call that moved nothing (the flush after a frame's end) reports the next frame's
    // header size, not the state of this one.
    if (ob.pos > 0 || ib.pos > in_before) last_rc = rc;
    parser.feed(std::string_view(out.data(), ob.pos), pack);
    return ob.pos == ob.size;
  };
  for (;;) {
    Frame f = read_frame(channel, kMaxPackFrame);
    if (f.flush()) break;
    if (f.kind != 'P') throw Error(ErrorCode::Refused, "protocol error: expected pack data");
    pack.stats.wire_bytes += f.payload.size();
    ZSTD_inBuffer ib{f.payload.data(), f.payload.size(), 0};
    while (ib.pos < ib.size) {
      inflate(ib);
      if (last_rc == 0 && ib.pos < ib.size) throw Error(ErrorCode::Refused, "protocol error: bytes after the pack");
    }
    // Flush whatever the decoder still holds for this input.
    for (;;) {
      ZSTD_inBuffer empty{nullptr, 0, 0};
      if (!inflate(empty)) break;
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
    const std::string& bytes = pack.objects[in_pack.at(id)].bytes;
    uint64_t w = chain_step_work(base_of[id], bytes.size());
    if (auto base = base_of[id]) {
      auto it = work.find(*base);
      w += it != work.end() ? it->second : t.chain.chain_work(*base);  // an old base: walk back to its keyframe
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
