// Bit-exact conversion between binary32 and binary64, NaN payloads included.
//
// A hardware float->double conversion quiets signalling NaNs, which would change the bits
// of a committed binary PLY/STL. These keep every payload bit: a double produced by
// widen() narrows back to the identical float.
#pragma once

#include <bit>
#include <cstdint>

namespace mvcs::core {

inline double widen(float f) {
  uint32_t b = std::bit_cast<uint32_t>(f);
  if ((b & 0x7F800000u) != 0x7F800000u || (b & 0x007FFFFFu) == 0) return double(f);
  uint64_t sign = uint64_t(b >> 31) << 63;
  uint64_t payload = uint64_t(b & 0x007FFFFFu) << 29;
  return std::bit_cast<double>(sign | (uint64_t(0x7FF) << 52) | payload);
}

inline float narrow(double d) {
  uint64_t b = std::bit_cast<uint64_t>(d);
  if ((b & 0x7FF0000000000000ull) != 0x7FF0000000000000ull || (b & 0x000FFFFFFFFFFFFFull) == 0)
    return float(d);
  uint32_t sign = uint32_t(b >> 63) << 31;
  uint32_t payload = uint32_t((b >> 29) & 0x007FFFFFu);
  if (payload == 0) payload = 1;  // a double-only NaN payload still narrows to a NaN
  return std::bit_cast<float>(sign | 0x7F800000u | payload);
}

}  // namespace mvcs::core
