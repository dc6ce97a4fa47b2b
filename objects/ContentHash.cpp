#include "objects/ContentHash.h"

#include <cryptopp/sha.h>

#include <string>

namespace mvcs::objects {

ObjectId hash_object(ObjectType type, std::string_view bytes) { return hash_object(type, {&bytes, 1}); }

ObjectId hash_object(ObjectType type, std::span<const std::string_view> parts) {
  size_t size = 0;
  for (std::string_view p : parts) size += p.size();
  std::string prefix = "mvcs ";
  prefix += type_name(type);
  prefix += ' ';
  prefix += std::to_string(size);
  prefix.push_back('\0');
  CryptoPP::SHA256 h;
  h.Update(reinterpret_cast<const CryptoPP::byte*>(prefix.data()), prefix.size());
  for (std::string_view p : parts) h.Update(reinterpret_cast<const CryptoPP::byte*>(p.data()), p.size());
  ObjectId id;
  h.Final(id.bytes.data());
  return id;
}

ObjectId sha256(std::string_view bytes) {
  CryptoPP::SHA256 h;
  h.Update(reinterpret_cast<const CryptoPP::byte*>(bytes.data()), bytes.size());
  ObjectId id;
  h.Final(id.bytes.data());
  return id;
}

}  // namespace mvcs::objects
