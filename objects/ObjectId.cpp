#include "objects/ObjectId.h"

#include <cstring>

#include "objects/Hex.h"

namespace mvcs::objects {

bool ObjectId::is_zero() const {
  for (uint8_t b : bytes)
    if (b) return false;
  return true;
}

std::string to_hex(std::string_view bytes) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string s(bytes.size() * 2, '0');
  for (size_t i = 0; i < bytes.size(); ++i) {
    auto b = static_cast<unsigned char>(bytes[i]);
    s[2 * i] = digits[b >> 4];
    s[2 * i + 1] = digits[b & 15];
  }
  return s;
}

std::string ObjectId::hex() const { return to_hex(raw()); }

std::string ObjectId::short_hex(size_t n) const { return hex().substr(0, n); }

std::optional<ObjectId> ObjectId::from_hex(std::string_view hex) {
  if (hex.size() != kSize * 2) return std::nullopt;
  ObjectId id;
  for (size_t i = 0; i < hex.size(); ++i) {
    char c = hex[i];
    int v = c >= '0' && c <= '9' ? c - '0' : c >= 'a' && c <= 'f' ? c - 'a' + 10
          : c >= 'A' && c <= 'F' ? c - 'A' + 10 : -1;
    if (v < 0) return std::nullopt;
    id.bytes[i / 2] = uint8_t(id.bytes[i / 2] | (i % 2 ? v : v << 4));
  }
  return id;
}

ObjectId ObjectId::from_raw(std::string_view raw) {
  ObjectId id;
  std::memcpy(id.bytes.data(), raw.data(), kSize);
  return id;
}

}  // namespace mvcs::objects
