#include "objects/ByteReader.h"

#include <bit>
#include <cstring>

#include "objects/CorruptObject.h"
#include "objects/Decimal.h"

namespace mvcs::objects {

void ByteReader::fail(const std::string& why) const {
  throw CorruptObject(what_ + ": " + why);
}

std::string_view ByteReader::view(size_t n) {
  if (n > p_.size()) fail("truncated (wanted " + std::to_string(n) + " bytes, " +
                          std::to_string(p_.size()) + " left)");
  std::string_view v = p_.substr(0, n);
  p_.remove_prefix(n);
  return v;
}

uint8_t ByteReader::u8() { return uint8_t(view(1)[0]); }

uint32_t ByteReader::u32le() {
  auto v = view(4);
  uint32_t r = 0;
  for (int i = 0; i < 4; ++i) r |= uint32_t(uint8_t(v[i])) << (8 * i);
  return r;
}

uint64_t ByteReader::u64le() {
  auto v = view(8);
  uint64_t r = 0;
  for (int i = 0; i < 8; ++i) r |= uint64_t(uint8_t(v[i])) << (8 * i);
  return r;
}

uint64_t ByteReader::varint() {
  uint64_t r = 0;
  for (int shift = 0; shift < 64; shift += 7) {
    if (p_.empty()) fail("truncated varint");
    uint8_t b = uint8_t(p_[0]);
    p_.remove_prefix(1);
    r |= uint64_t(b & 0x7F) << shift;
    if (!(b & 0x80)) return r;
  }
  fail("varint longer than 64 bits");
}

uint64_t ByteReader::count(uint64_t limit) {
  uint64_t n = varint();
  if (n > limit) fail("count " + std::to_string(n) + " exceeds " + std::to_string(limit));
  return n;
}

float ByteReader::f32() { return std::bit_cast<float>(u32le()); }
double ByteReader::f64_bits() { return std::bit_cast<double>(u64le()); }

double ByteReader::decimal_of(int64_t mantissa, int64_t exponent) const {
  if (exponent < -400 || exponent > 400) fail("decimal exponent out of range");
  const std::optional<double> v = compose_decimal(mantissa, exponent);
  if (!v) fail("bad decimal");
  return *v;
}

namespace {

int64_t unzigzag(uint64_t z) { return int64_t(z >> 1) ^ -int64_t(z & 1); }

}  // namespace

double ByteReader::decimal() {
  uint64_t h = varint();
  if (h == 0) return f64_bits();
  int64_t exponent = unzigzag(h - 1);
  return decimal_of(svarint(), exponent);
}

double ByteReader::decimal_delta(DecimalStream& s) {
  uint64_t h = varint();
  if (h == 0) return f64_bits();
  if (h == 1) {
    s.mantissa = int64_t(uint64_t(s.mantissa) + uint64_t(svarint()));  // wraps, never UB
  } else {
    s.exponent = unzigzag(h - 2);
    s.mantissa = svarint();
  }
  return decimal_of(s.mantissa, s.exponent);
}

float ByteReader::f32_delta(uint32_t& prev) {
  int64_t bits = int64_t(prev) + svarint();
  if (bits < 0 || bits > int64_t(UINT32_MAX)) fail("float bits out of range");
  prev = uint32_t(bits);
  return std::bit_cast<float>(prev);
}

std::string ByteReader::str() {
  uint64_t n = count(p_.size());
  return std::string(view(n));
}

ObjectId ByteReader::id() { return ObjectId::from_raw(view(ObjectId::kSize)); }

void ByteReader::expect_done() {
  if (!p_.empty()) fail(std::to_string(p_.size()) + " trailing bytes");
}

}  // namespace mvcs::objects
