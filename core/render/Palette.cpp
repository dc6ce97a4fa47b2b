#include "core/render/Palette.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iterator>

namespace mvcs::core::render {

Rgba ink_on(Rgba background) {
  double luma = 0.299 * background.r + 0.587 * background.g + 0.114 * background.b;
  return luma > 128 ? kDarkInk : kLightInk;
}

Rgba move_color(Rgba hue, double fraction) {
  if (!(fraction > 0)) return kNeutralGray;
  return blend(kNeutralGray, hue, kMoveFloor + (1 - kMoveFloor) * std::min(1.0, fraction));
}

Rgba age_color(double t) {
  // viridis (matplotlib) at 0, 1/6, .., 1: lightness rises evenly, so order reads as time.
  static constexpr Rgba stops[] = {{68, 1, 84, 255},    {65, 68, 135, 255},  {42, 120, 142, 255}, {34, 168, 132, 255},
                                   {122, 209, 81, 255}, {189, 223, 38, 255}, {253, 231, 37, 255}};
  t = std::clamp(t, 0.0, 1.0) * 6;
  int i = std::min(5, int(t));
  return blend(stops[i], stops[i + 1], t - i);
}

Rgba distance_color(double t) {
  static constexpr Rgba stops[] = {
      {0, 0, 0, 255}, {20, 40, 220, 255}, {30, 190, 60, 255}, {230, 40, 30, 255}, {110, 0, 0, 255}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  int i = std::min(3, int(t));
  return blend(stops[i], stops[i + 1], t - i);
}

Rgba workflow_color(size_t w) {
  static constexpr Rgba colors[] = {{220, 40, 40, 255},  {40, 170, 60, 255},  {235, 200, 20, 255},
                                    {40, 90, 230, 255},  {150, 60, 190, 255}, {240, 130, 30, 255},
                                    {30, 170, 180, 255}, {120, 80, 40, 255}};
  return colors[w % std::size(colors)];
}

Rgba label_color(uint64_t label) {
  uint64_t h = (label + 1) * 0x9e3779b97f4a7c15ULL;
  h ^= h >> 29;
  h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 32;
  // Bright enough to stand apart from kUnmatchedDarkRed and from the edges.
  auto channel = [&](int shift) { return static_cast<uint8_t>(70 + ((h >> shift) & 0xff) * 185 / 255); };
  return {channel(0), channel(8), channel(16), 255};
}

}  // namespace mvcs::core::render
