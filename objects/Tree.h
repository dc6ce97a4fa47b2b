// A directory: named entries, sorted by name bytes (docs/format.md, "Tree").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "objects/ObjectId.h"

namespace mvcs::objects {

enum class EntryKind : uint8_t { Blob = 1, Mesh = 2, Tree = 3 };

struct TreeEntry {
  std::string name;     // one path component: not empty, ".", "..", ".mvcs"; no '/', '\\' or NUL
  EntryKind kind = EntryKind::Blob;
  bool executable = false;
  ObjectId id;          // blob, mesh delta or tree object
  ObjectId content;     // meshes: the content id (objects/MeshSnapshot.h); else == id
  bool operator==(const TreeEntry&) const = default;
};

struct Tree {
  std::vector<TreeEntry> entries;  // sorted by name, names unique
};

// Whether `name` may be a tree entry (a checkout can never leave the work tree through it).
bool valid_entry_name(std::string_view name);

std::string encode_tree(const Tree& tree);  // entries must already be sorted and valid
Tree decode_tree(std::string_view bytes);   // throws CorruptObject, also on unsafe names

}  // namespace mvcs::objects
