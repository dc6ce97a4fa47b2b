#include "core/layout/NumberStyle.h"

#include <algorithm>
#include <charconv>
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

}  // namespace

size_t format(double value, const NumberStyle& style, char* out) {
  constexpr size_t kRoom = 400;
  std::to_chars_result r;
  switch (style.kind) {
    case NumberStyle::Kind::Shortest: r = std::to_chars(out, out + kRoom, value); break;
    case NumberStyle::Kind::Fixed: r = std::to_chars(out, out + kRoom, value, std::chars_format::fixed, style.precision); break;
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
