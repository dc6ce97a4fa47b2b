// Reads what ByteWriter wrote. Every read is bounds-checked: malformed input raises
// CorruptObject naming `what` (the object being decoded), never undefined behaviour.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "objects/DecimalStream.h"
#include "objects/ObjectId.h"

namespace mvcs::objects {

class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string what) : p_(bytes), what_(std::move(what)) {}

  uint8_t u8();
  uint32_t u32le();
  uint64_t u64le();
  uint64_t varint();
  int64_t svarint() {
    uint64_t v = varint();
    return int64_t(v >> 1) ^ -int64_t(v & 1);
  }
  // A varint that must not exceed `limit` (a count that sizes an allocation).
  uint64_t count(uint64_t limit);
  float f32();
  double f64_bits();
  double decimal();
  double decimal_delta(DecimalStream& s);
  // compose_decimal() (objects/Decimal.h) of a decimal read from the bytes; an exponent
  // beyond ±400, or a value beyond a double's range, is malformed.
  double decimal_of(int64_t mantissa, int64_t exponent) const;
  float f32_delta(uint32_t& prev_bits);
  std::string str();
  std::string_view view(size_t n);
  ObjectId id();

  bool done() const { return p_.empty(); }
  size_t remaining() const { return p_.size(); }
  void expect_done();
  [[noreturn]] void fail(const std::string& why) const;

 private:
  std::string_view p_;
  std::string what_;
};

}  // namespace mvcs::objects
