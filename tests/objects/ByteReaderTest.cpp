#include "objects/ByteReader.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <random>
#include <string>
#include <vector>

#include "objects/ByteWriter.h"
#include "objects/DecimalStream.h"

namespace mvcs::objects {
namespace {

// Every double written as a decimal reads back with the same bits, whichever way the
// reader composes it (the fast path for short mantissas and small exponents, or the
// general one).
TEST(ByteReader, DecimalsReadBackBitExactly) {
  std::mt19937_64 rng(5);
  std::vector<double> values = {0.0, 1.0, -1.0, 0.1, 0.3, 1e22, 1e23, 9007199254740991.0, 9007199254740993.0,
                                1e-22, 1e-23, 123456789012345678.0, 5e-324, 1.7976931348623157e308, 2.027,
                                -3.121, 0.000001, 1234.5678e-20};
  for (int i = 0; i < 200000; ++i) {
    // Decimal spellings as files have them: a few to seventeen digits, any exponent.
    int64_t m = int64_t(rng() % 2000000000000000000ull) - 1000000000000000000ll;
    m /= int64_t(1) << (rng() % 60);
    int e = int(rng() % 80) - 40;
    std::string text = std::to_string(m) + "e" + std::to_string(e);
    double v = 0;
    std::from_chars(text.data(), text.data() + text.size(), v);
    values.push_back(v);
    values.push_back(std::bit_cast<double>(rng()));  // any bits: NaNs and infinities too
  }
  ByteWriter w;
  DecimalStream ws;
  for (double v : values) w.decimal_delta(v, ws);
  for (double v : values) w.decimal(v);
  std::string bytes = w.take();
  ByteReader r(bytes, "decimals");
  DecimalStream rs;
  for (double v : values) ASSERT_EQ(std::bit_cast<uint64_t>(r.decimal_delta(rs)), std::bit_cast<uint64_t>(v)) << v;
  for (double v : values) ASSERT_EQ(std::bit_cast<uint64_t>(r.decimal()), std::bit_cast<uint64_t>(v)) << v;
  r.expect_done();
}

}  // namespace
}  // namespace mvcs::objects
