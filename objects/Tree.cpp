#include "objects/Tree.h"

#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"

namespace mvcs::objects {

bool valid_entry_name(std::string_view name) {
  if (name.empty() || name == "." || name == "..") return false;
  static constexpr std::string_view kStore = ".mvcs";
  if (name.size() == kStore.size()) {
    bool same = true;
    for (size_t i = 0; i < name.size(); ++i) same &= char(name[i] | 0x20) == kStore[i];
    if (same) return false;
  }
  for (unsigned char c : name)
    if (c == '/' || c == '\\' || c < 0x20 || c == 0x7F) return false;
  return true;
}

std::string encode_tree(const Tree& tree) {
  ByteWriter w;
  w.u8(1);  // tree format version
  w.varint(tree.entries.size());
  for (const auto& e : tree.entries) {
    w.u8(uint8_t(e.kind));
    w.u8(e.executable);
    w.str(e.name);
    w.id(e.id);
    if (e.kind == EntryKind::Mesh) w.id(e.content);
  }
  return w.take();
}

Tree decode_tree(std::string_view bytes) {
  ByteReader r(bytes, "tree");
  if (r.u8() != 1) r.fail("unknown tree version");
  Tree t;
  t.entries.resize(r.count(r.remaining() / 34));
  for (size_t i = 0; i < t.entries.size(); ++i) {
    auto& e = t.entries[i];
    uint8_t kind = r.u8();
    if (kind < 1 || kind > 3) r.fail("bad entry kind");
    e.kind = EntryKind(kind);
    uint8_t exec = r.u8();
    if (exec > 1) r.fail("bad entry mode");
    e.executable = exec;
    e.name = r.str();
    if (!valid_entry_name(e.name)) r.fail("unsafe entry name '" + e.name + "'");
    if (i > 0 && !(t.entries[i - 1].name < e.name)) r.fail("entries not sorted or not unique");
    e.id = r.id();
    e.content = e.kind == EntryKind::Mesh ? r.id() : e.id;
  }
  r.expect_done();
  return t;
}

}  // namespace mvcs::objects
