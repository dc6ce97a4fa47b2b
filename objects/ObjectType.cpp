#include "objects/ObjectType.h"

namespace mvcs::objects {

std::string_view type_name(ObjectType t) {
  switch (t) {
    case ObjectType::Blob: return "blob";
    case ObjectType::MeshSnapshot: return "mesh";
    case ObjectType::MeshDelta: return "delta";
    case ObjectType::Tree: return "tree";
    case ObjectType::Commit: return "commit";
    case ObjectType::Tag: return "tag";
  }
  return "unknown";
}

std::optional<ObjectType> type_from_byte(uint8_t b) {
  if (b >= 1 && b <= 6) return ObjectType(b);
  return std::nullopt;
}

std::optional<ObjectType> type_from_name(std::string_view name) {
  for (uint8_t b = 1; b <= 6; ++b)
    if (type_name(ObjectType(b)) == name) return ObjectType(b);
  return std::nullopt;
}

}  // namespace mvcs::objects
