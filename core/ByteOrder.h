// Loading and storing fixed-size scalars in a chosen byte order, for the binary formats.
//
// Contract: load<T>(p, big_endian) reads sizeof(T) bytes at p (no alignment needed) and
// store<T>(p, v, big_endian) writes them; both are bit-exact (no float conversion).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace mvcs::core {

template <class U>
inline U byteswap_unsigned(U v) {
  static_assert(std::is_unsigned_v<U>);
  if constexpr (sizeof(U) == 1) return v;
  else if constexpr (sizeof(U) == 2) return U(__builtin_bswap16(v));
  else if constexpr (sizeof(U) == 4) return U(__builtin_bswap32(v));
  else return U(__builtin_bswap64(v));
}

template <class T>
inline T load(const void* p, bool big_endian) {
  using U = std::conditional_t<
      sizeof(T) == 1, uint8_t,
      std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
  U u;
  std::memcpy(&u, p, sizeof(U));
  if (big_endian != (std::endian::native == std::endian::big)) u = byteswap_unsigned(u);
  return std::bit_cast<T>(u);
}

template <class T>
inline void store(void* p, T v, bool big_endian) {
  using U = std::conditional_t<
      sizeof(T) == 1, uint8_t,
      std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
  U u = std::bit_cast<U>(v);
  if (big_endian != (std::endian::native == std::endian::big)) u = byteswap_unsigned(u);
  std::memcpy(p, &u, sizeof(U));
}

}  // namespace mvcs::core
