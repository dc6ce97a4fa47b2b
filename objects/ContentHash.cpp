#include "objects/ContentHash.h"

#include <nettle/sha2.h>

#include <string>

namespace mvcs::objects {

ObjectId hash_object(ObjectType type, std::string_view bytes) {
  std::string prefix = "mvcs ";
  prefix += type_name(type);
  prefix += ' ';
  prefix += std::to_string(bytes.size());
  prefix.push_back('\0');
  sha256_ctx h;
  sha256_init(&h);
  sha256_update(&h, prefix.size(), reinterpret_cast<const uint8_t*>(prefix.data()));
  sha256_update(&h, bytes.size(), reinterpret_cast<const uint8_t*>(bytes.data()));
  ObjectId id;
  sha256_digest(&h, id.bytes.size(), id.bytes.data());
  return id;
}

ObjectId sha256(std::string_view bytes) {
  sha256_ctx h;
  sha256_init(&h);
  sha256_update(&h, bytes.size(), reinterpret_cast<const uint8_t*>(bytes.data()));
  ObjectId id;
  sha256_digest(&h, id.bytes.size(), id.bytes.data());
  return id;
}

}  // namespace mvcs::objects
