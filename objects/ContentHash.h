// Object identity: SHA-256 over "mvcs <type> <length>\0" followed by the object's bytes
// (docs/format.md, "Object ids"). Frozen by tests/objects/ContentHashTest.cpp.
#pragma once

#include <span>
#include <string_view>

#include "objects/ObjectId.h"
#include "objects/ObjectType.h"

namespace mvcs::objects {

ObjectId hash_object(ObjectType type, std::string_view bytes);
// The same id for bytes given as consecutive parts.
ObjectId hash_object(ObjectType type, std::span<const std::string_view> parts);

// SHA-256 of arbitrary bytes, for face hashes and tests.
ObjectId sha256(std::string_view bytes);

}  // namespace mvcs::objects
