// The kinds of stored objects. The numeric values are part of the on-disk format.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace mvcs::objects {

enum class ObjectType : uint8_t {
  Blob = 1,          // any file that is not a mesh, byte for byte
  MeshSnapshot = 2,  // a whole mesh (keyframes); its id is the mesh's content id
  MeshDelta = 3,     // one version of a mesh as a change against its base delta
  Tree = 4,
  Commit = 5,
  Tag = 6,
};

std::string_view type_name(ObjectType t);  // "blob", "mesh", "delta", "tree", "commit", "tag"
std::optional<ObjectType> type_from_name(std::string_view name);
std::optional<ObjectType> type_from_byte(uint8_t b);

}  // namespace mvcs::objects
