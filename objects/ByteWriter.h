// Appends the primitive encodings of docs/format.md ("Primitives") to a byte string.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "objects/DecimalStream.h"
#include "objects/ObjectId.h"

namespace mvcs::objects {

class ByteWriter {
 public:
  void u8(uint8_t v) { out_.push_back(char(v)); }
  void u32le(uint32_t v);
  void u64le(uint64_t v);
  void varint(uint64_t v);                     // LEB128, 7 bits a byte, low first
  void svarint(int64_t v) { varint(uint64_t(v << 1) ^ uint64_t(v >> 63)); }  // zigzag
  void f32(float v);                           // IEEE bits, little endian
  void f64_bits(double v);                     // IEEE bits, little endian
  // A double as its shortest round-trip decimal (mantissa, exponent), or its raw bits
  // when it has no such form (NaN, Inf, -0.0). Exact: read_decimal gives the same bits.
  void decimal(double v);
  // The same, delta-coded against the previous value of a stream (docs/format.md,
  // "decimalΔ"): neighbouring coordinates share an exponent and differ in few digits.
  void decimal_delta(double v, DecimalStream& s);
  // binary32 bits delta-coded against the previous value of a stream ("f32Δ").
  void f32_delta(float v, uint32_t& prev_bits);
  void str(std::string_view s) { varint(s.size()); out_.append(s); }
  void id(const ObjectId& id) { out_.append(id.raw()); }
  void raw(std::string_view s) { out_.append(s); }

  std::string& bytes() { return out_; }
  std::string take() { return std::move(out_); }
  size_t size() const { return out_.size(); }

 private:
  std::string out_;
};

}  // namespace mvcs::objects
