#include "vcs/store/Index.h"

#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"

namespace mvcs::vcs {

std::string encode_index_entry(const IndexEntry& e) {
  objects::ByteWriter w;
  w.u8(2);
  w.u8(uint8_t(e.kind));
  w.u8(e.executable);
  w.id(e.id);
  w.id(e.content);
  w.varint(e.stat.size);
  w.svarint(e.stat.mtime_ns);
  w.varint(e.stat.inode);
  w.svarint(e.staged_ns);
  w.u8(e.file ? 1 : 0);
  if (e.file) w.id(*e.file);
  return w.take();
}

IndexEntry decode_index_entry(std::string_view bytes) {
  objects::ByteReader r(bytes, "index entry");
  const uint8_t version = r.u8();
  if (version != 1 && version != 2) r.fail("unknown index entry version");
  IndexEntry e;
  uint8_t kind = r.u8();
  if (kind != 1 && kind != 2) r.fail("bad index entry kind");
  e.kind = objects::EntryKind(kind);
  e.executable = r.u8() != 0;
  e.id = r.id();
  e.content = r.id();
  e.stat.size = r.varint();
  e.stat.mtime_ns = r.svarint();
  e.stat.inode = r.varint();
  e.staged_ns = r.svarint();
  if (version >= 2) {
    uint8_t has_file = r.u8();
    if (has_file > 1) r.fail("bad index entry file flag");
    if (has_file) e.file = r.id();
  }
  r.expect_done();
  return e;
}

std::optional<IndexEntry> Index::get(std::string_view path) const {
  auto v = txn_.get(Table::Index, path);
  if (!v) return std::nullopt;
  return decode_index_entry(*v);
}

void Index::put(std::string_view path, const IndexEntry& e) { txn_.put(Table::Index, path, encode_index_entry(e)); }
void Index::remove(std::string_view path) { txn_.erase(Table::Index, path); }

std::map<std::string, IndexEntry> Index::all() const {
  std::map<std::string, IndexEntry> out;
  txn_.scan(Table::Index, "", [&](std::string_view k, std::string_view v) {
    out.emplace(std::string(k), decode_index_entry(v));
    return true;
  });
  return out;
}

void Index::clear() {
  for (const auto& [path, e] : all()) txn_.erase(Table::Index, path);
}

}  // namespace mvcs::vcs
