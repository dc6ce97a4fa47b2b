// How a text mesh file spells the numbers of one stream (positions, normals, ...): the
// printf conversion its writer used, so that a file's numbers can be written again
// byte for byte from the values they were parsed into.
//
// Contract
// - format() appends the spelling of a value under a style. For Fixed, Scientific and
//   General it is exactly C's printf("%.*f" / "%.*e" / "%.*g") in the "C" locale, with
//   the exponent padded to `exponent_digits` (glibc and most writers print at least 2
//   digits, MSVC's runtime 3). Shortest is std::to_chars' shortest round-trip form.
// - A value read from a token spelled in a style formats back to that token exactly
//   when the token is the style's spelling of its own value; detect() picks the style
//   under which most sampled tokens do.
// - Pure functions; thread-safe.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace mvcs::core::layout {

struct NumberStyle {
  enum class Kind : uint8_t { Shortest = 0, Fixed = 1, Scientific = 2, General = 3 };
  Kind kind = Kind::Shortest;
  uint8_t precision = 0;        // %.Nf / %.Ne: digits after the point; %.Ng: significant digits
  uint8_t exponent_digits = 2;  // Scientific and General: minimum exponent digits (2 or 3)

  bool operator==(const NumberStyle&) const = default;
};

// Appends `value` spelled in `style` to `out`; returns the number of bytes written
// (at most 400, as for printf("%.17f", 1e308)).
size_t format(double value, const NumberStyle& style, char* out);
// The same for a binary32 value held in a double: Shortest is the float's shortest form.
size_t format_float32(double value, const NumberStyle& style, char* out);
std::string format(double value, const NumberStyle& style);

// A token and the value it was parsed into, for style detection.
struct NumberSample {
  std::string_view token;
  double value;
  bool float32 = false;  // a binary32 value (PLY float): Shortest means the float's shortest form
};

// The style under which the most samples format back to their tokens; ties keep
// Shortest, then the candidates in the order they are tried. Shortest for no samples.
NumberStyle detect(const std::vector<NumberSample>& samples);

}  // namespace mvcs::core::layout
