// A directory: named entries, sorted by name bytes (docs/format.md, "Tree").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "objects/ObjectId.h"

namespace mvcs::objects {

enum class EntryKind : uint8_t { Blob = 1, Mesh = 2, Tree = 3 };

// The longest path a tree may hold, in bytes (entry names joined by '/'): the store keys
// the index by path, in keys of at most 511 bytes with the table's byte. A name takes at
// least two bytes of it with its '/', so trees nest at most 255 levels deep. Every reader
// of trees (checkout, receive, fsck) refuses a tree that passes it; `add` refuses a
// longer path with its name.
inline constexpr size_t kMaxPathBytes = 510;

struct TreeEntry {
  std::string name;     // one path component (valid_entry_name)
  EntryKind kind = EntryKind::Blob;
  bool executable = false;
  ObjectId id;          // blob, mesh delta or tree object
  ObjectId content;     // meshes: the content id (objects/MeshSnapshot.h); else == id
  bool operator==(const TreeEntry&) const = default;
};

struct Tree {
  std::vector<TreeEntry> entries;  // sorted by name, names unique
};

// Whether `name` may be a tree entry: not empty, "." or "..", no '/', '\\' or control
// characters (bytes below 0x20, and 0x7F), and not ".mvcs" in any case (a checkout on a
// case-insensitive file system would write ".MVCS/hooks" into .mvcs). A checkout can
// never leave the work tree, or reach into .mvcs, through such a name.
bool valid_entry_name(std::string_view name);

std::string encode_tree(const Tree& tree);  // entries must already be sorted and valid
Tree decode_tree(std::string_view bytes);   // throws CorruptObject, also on unsafe names

}  // namespace mvcs::objects
