#include "objects/Decimal.h"

#include <cfloat>
#include <charconv>
#include <cmath>

namespace mvcs::objects {

bool split_decimal(double v, int64_t& mantissa, int64_t& exponent) {
  if (!std::isfinite(v) || (v == 0.0 && std::signbit(v))) return false;
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::scientific);
  // buf = [-]d[.ddd]e[+-]xx
  int64_t m = 0;
  int digits_after_point = 0;
  bool negative = false, after_point = false;
  char* p = buf;
  if (*p == '-') {
    negative = true;
    ++p;
  }
  for (; p < r.ptr && *p != 'e'; ++p) {
    if (*p == '.') {
      after_point = true;
      continue;
    }
    m = m * 10 + (*p - '0');
    if (after_point) ++digits_after_point;
  }
  int exp10 = 0;
  std::from_chars(p + 1 + (p[1] == '+'), r.ptr, exp10);
  exponent = int64_t(exp10) - digits_after_point;
  mantissa = negative ? -m : m;
  return true;
}

static_assert(FLT_EVAL_METHOD == 0, "the decimal fast path needs double arithmetic in double precision");

std::optional<double> compose_decimal(int64_t mantissa, int64_t exponent) {
  if (exponent < -400 || exponent > 400) return std::nullopt;
  // Clinger's fast path: a mantissa below 2^53 and a power of ten up to 1e22 are both
  // exact doubles, so one IEEE multiplication or division rounds the decimal correctly,
  // as from_chars would (x86-64 computes in SSE2 doubles, rounding to nearest).
  static constexpr double kPowers[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                       1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
  constexpr int64_t kExact = int64_t(1) << 53;
  if (mantissa > -kExact && mantissa < kExact && exponent >= -22 && exponent <= 22)
    return exponent < 0 ? double(mantissa) / kPowers[-exponent] : double(mantissa) * kPowers[exponent];
  char buf[64];
  auto end = std::to_chars(buf, buf + 40, mantissa).ptr;
  *end++ = 'e';
  end = std::to_chars(end, buf + sizeof buf, exponent).ptr;
  double v = 0;
  if (std::from_chars(buf, end, v).ec != std::errc()) return std::nullopt;
  return v;
}

}  // namespace mvcs::objects
