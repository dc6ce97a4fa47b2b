#include "core/layout/NumberStyle.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <string>

namespace mvcs::core::layout {
namespace {

std::string printf_fixed(double v, int p) {
  char buf[400];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, p).ptr);
}

// format()'s fast path for Fixed must spell every value exactly as printf does: values
// read from decimals of every precision (the common case, never near a tie), values a
// few ulps away from them, exact ties (x.5 at the last digit), random bits of every
// magnitude, and the edges (zero, negative zero, 2^52 and beyond, denormals).
TEST(NumberStyle, FixedSpellsExactlyAsPrintf) {
  std::mt19937_64 rng(17);
  size_t checked = 0;
  auto check = [&](double v, int p) {
    ASSERT_EQ(format(v, {NumberStyle::Kind::Fixed, uint8_t(p), 2}), printf_fixed(v, p)) << v << " %." << p << "f";
    ++checked;
  };
  for (int p = 0; p <= 17; ++p) {
    for (int i = 0; i < 20000; ++i) {
      int64_t m = int64_t(rng() % 100000000000ull) - 50000000000ll;
      double v = double(m) / std::pow(10.0, p);
      check(v, p);
      check(std::nextafter(v, 1e300), p);
      check(std::nextafter(v, -1e300), p);
      check((double(m) + 0.5) / std::pow(10.0, p), p);  // a tie, or the nearest double to one
      uint64_t bits = rng();
      double r;
      std::memcpy(&r, &bits, sizeof r);
      if (std::isfinite(r) && std::fabs(r) < 1e30) check(r, p);
      check(std::ldexp(double(rng() % 1000000) / 1e6, int(rng() % 80) - 40), p);
    }
    for (double v : {0.0, -0.0, 0.5, 1.5, 2.5, -0.5, 0x1p52, 0x1p52 - 1, 0x1p53, 1e15, 1e16, 1e22, 4.9e-324, -1e-300,
                     0.125, 0.375, 1e-7, -1e-7, 2.027000, 3.121})
      check(v, p);
  }
  EXPECT_GT(checked, 1900000u);
}

}  // namespace
}  // namespace mvcs::core::layout
