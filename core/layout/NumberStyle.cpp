#include "core/layout/NumberStyle.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>

namespace mvcs::core::layout {
namespace {

// to_chars writes at least two exponent digits; a three-digit style pads them.
size_t pad_exponent(char* out, size_t n, uint8_t digits) {
  char* e = static_cast<char*>(std::memchr(out, 'e', n));
  if (!e || digits <= 2) return n;
  char* first = e + 2;  // after 'e' and its sign
  size_t have = size_t(out + n - first);
  if (have >= digits) return n;
  size_t pad = digits - have;
  std::memmove(first + pad, first, have);
  std::memset(first, '0', pad);
  return n + pad;
}

// The candidate styles a token's spelling suggests.
void candidates(std::string_view t, std::vector<NumberStyle>& out) {
  using K = NumberStyle::Kind;
  size_t e = t.find_first_of("eE");
  std::string_view mant = t.substr(0, e);
  size_t dot = mant.find('.');
  uint8_t decimals = dot == mant.npos ? 0 : uint8_t(std::min<size_t>(mant.size() - dot - 1, 60));
  size_t digits = 0, lead = 0;
  bool nonzero = false;
  for (char c : mant) {
    if (c < '0' || c > '9') continue;
    if (c != '0') nonzero = true;
    if (nonzero) ++digits;
    else ++lead;
  }
  if (e != t.npos) {
    uint8_t exp_digits = 0;
    for (size_t i = e + 1; i < t.size(); ++i)
      if (t[i] >= '0' && t[i] <= '9') ++exp_digits;
    exp_digits = std::max<uint8_t>(exp_digits, 2);
    out.push_back({K::Scientific, decimals, exp_digits});
    for (uint8_t p : {uint8_t(6), uint8_t(std::clamp<size_t>(digits, 1, 17))}) out.push_back({K::General, p, exp_digits});
  } else {
    out.push_back({K::Fixed, decimals, 2});
    for (uint8_t p : {uint8_t(6), uint8_t(std::clamp<size_t>(digits, 1, 17))}) out.push_back({K::General, p, 2});
  }
}

// printf("%.*f", p, value) without the general algorithm, for values whose exact
// product with 10^p lies well inside a double's integers: the computed product is then
// within half an ulp of the exact one, so away from a tie (.5) both round to the same
// integer, which is written with the point inserted. Returns 0 where it cannot be sure
// (near a tie, too large, not finite, p > 15); the caller then uses to_chars. A text mesh
// of decimals read back (2.027000 is 2.0269999999999997...) is never near a tie.
size_t format_fixed_fast(double value, uint8_t p, char* out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                      1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
  if (p > 15) return 0;
  const double y = std::fabs(value) * kPow10[p];
  if (!(y < 0x1p52)) return 0;
  const double whole = std::floor(y);
  const double frac = y - whole;  // exact below 2^52
  if (std::fabs(frac - 0.5) <= y * 0x1p-52 + 0x1p-1074) return 0;
  uint64_t m = uint64_t(whole) + (frac > 0.5);
  char digits[24];
  char* end = digits + sizeof digits;
  char* d = end;
  do {
    *--d = char('0' + m % 10);
    m /= 10;
  } while (m);
  while (size_t(end - d) <= p) *--d = '0';  // at least one digit before the point
  char* o = out;
  if (std::signbit(value)) *o++ = '-';
  const size_t before = size_t(end - d) - p;
  std::memcpy(o, d, before);
  o += before;
  if (p) {
    *o++ = '.';
    std::memcpy(o, d + before, p);
    o += p;
  }
  return size_t(o - out);
}

}  // namespace

size_t format(double value, const NumberStyle& style, char* out) {
  constexpr size_t kRoom = 400;
  std::to_chars_result r{out, std::errc()};
  switch (style.kind) {
    case NumberStyle::Kind::Shortest: r = std::to_chars(out, out + kRoom, value); break;
    case NumberStyle::Kind::Fixed:
      if (size_t n = format_fixed_fast(value, style.precision, out)) return n;
      r = std::to_chars(out, out + kRoom, value, std::chars_format::fixed, style.precision);
      break;
    case NumberStyle::Kind::Scientific:
      r = std::to_chars(out, out + kRoom, value, std::chars_format::scientific, style.precision);
      return pad_exponent(out, size_t(r.ptr - out), style.exponent_digits);
    case NumberStyle::Kind::General:
      r = std::to_chars(out, out + kRoom, value, std::chars_format::general, style.precision);
      return pad_exponent(out, size_t(r.ptr - out), style.exponent_digits);
  }
  return size_t(r.ptr - out);
}

size_t format_float32(double value, const NumberStyle& style, char* out) {
  if (style.kind != NumberStyle::Kind::Shortest) return format(value, style, out);
  return size_t(std::to_chars(out, out + 400, float(value)).ptr - out);
}

std::string format(double value, const NumberStyle& style) {
  char buf[400];
  return std::string(buf, format(value, style, buf));
}

NumberStyle detect(const std::vector<NumberSample>& samples) {
  std::vector<NumberStyle> tried{NumberStyle{}};
  for (const NumberSample& s : samples) {
    std::vector<NumberStyle> c;
    candidates(s.token, c);
    for (const NumberStyle& st : c)
      if (std::find(tried.begin(), tried.end(), st) == tried.end()) tried.push_back(st);
    if (tried.size() > 48) break;
  }
  NumberStyle best;
  size_t best_hits = 0;
  char buf[400];
  for (const NumberStyle& st : tried) {
    size_t hits = 0;
    for (const NumberSample& s : samples) {
      size_t n = s.float32 ? format_float32(s.value, st, buf) : format(s.value, st, buf);
      hits += std::string_view(buf, n) == s.token;
    }
    if (hits > best_hits) best = st, best_hits = hits;
  }
  return best;
}

}  // namespace mvcs::core::layout
