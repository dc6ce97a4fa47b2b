// The name of a stored object: SHA-256 of its type and canonical bytes (docs/format.md).
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace mvcs::objects {

struct ObjectId {
  static constexpr size_t kSize = 32;
  std::array<uint8_t, kSize> bytes{};

  bool is_zero() const;
  std::string hex() const;                  // 64 lowercase hex digits
  std::string short_hex(size_t n = 10) const;
  std::string_view raw() const { return {reinterpret_cast<const char*>(bytes.data()), kSize}; }

  static std::optional<ObjectId> from_hex(std::string_view hex);  // exactly 64 hex digits
  static ObjectId from_raw(std::string_view raw);                  // raw.size() == kSize

  auto operator<=>(const ObjectId&) const = default;
};

struct ObjectIdHash {
  size_t operator()(const ObjectId& id) const {
    size_t h;
    __builtin_memcpy(&h, id.bytes.data(), sizeof h);
    return h;
  }
};

}  // namespace mvcs::objects
