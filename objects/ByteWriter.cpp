#include "objects/ByteWriter.h"

#include <bit>
#include <cstring>

#include "objects/Decimal.h"

namespace mvcs::objects {

void ByteWriter::u32le(uint32_t v) {
  for (int i = 0; i < 4; ++i) out_.push_back(char(v >> (8 * i)));
}

void ByteWriter::u64le(uint64_t v) {
  for (int i = 0; i < 8; ++i) out_.push_back(char(v >> (8 * i)));
}

void ByteWriter::varint(uint64_t v) {
  while (v >= 0x80) {
    out_.push_back(char(v | 0x80));
    v >>= 7;
  }
  out_.push_back(char(v));
}

void ByteWriter::f32(float v) { u32le(std::bit_cast<uint32_t>(v)); }
void ByteWriter::f64_bits(double v) { u64le(std::bit_cast<uint64_t>(v)); }

namespace {

uint64_t zigzag(int64_t v) { return uint64_t(v << 1) ^ uint64_t(v >> 63); }

}  // namespace

// Decimal form: varint h; h == 0 means 8 raw bytes follow. Otherwise the exponent is
// unzigzag(h - 1) and a zigzag mantissa follows; the value is mantissa * 10^exponent as
// parsed by from_chars, which restores the exact double because the digits are the
// shortest round-trip form (to_chars). Typical artist data ("0.499000") takes 3-4 bytes.
void ByteWriter::decimal(double v) {
  int64_t m, e;
  if (!split_decimal(v, m, e)) {
    varint(0);
    f64_bits(v);
    return;
  }
  varint(zigzag(e) + 1);
  svarint(m);
}

// Delta form: varint h; 0: raw bits follow; 1: same exponent as the stream's last value,
// then zigzag(mantissa - last mantissa); else exponent unzigzag(h - 2), then mantissa.
void ByteWriter::decimal_delta(double v, DecimalStream& s) {
  int64_t m, e;
  if (!split_decimal(v, m, e)) {
    varint(0);
    f64_bits(v);
    return;
  }
  if (e == s.exponent) {
    varint(1);
    svarint(m - s.mantissa);
  } else {
    varint(zigzag(e) + 2);
    svarint(m);
  }
  s.exponent = e;
  s.mantissa = m;
}

void ByteWriter::f32_delta(float v, uint32_t& prev) {
  uint32_t bits = std::bit_cast<uint32_t>(v);
  svarint(int64_t(bits) - int64_t(prev));
  prev = bits;
}

}  // namespace mvcs::objects
