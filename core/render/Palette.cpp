#include "core/render/Palette.h"

#include <algorithm>
#include <cmath>

namespace mvcs::core::render {

Rgba ink_on(Rgba background) {
  double luma = 0.299 * background.r + 0.587 * background.g + 0.114 * background.b;
  return luma > 128 ? kDarkInk : kLightInk;
}

Rgba age_color(double t) {
  static constexpr Rgba stops[] = {{30, 60, 160, 255}, {30, 160, 170, 255}, {240, 210, 60, 255}, {210, 40, 40, 255}};
  t = std::clamp(t, 0.0, 1.0) * 3;
  int i = std::min(2, int(t));
  return blend(stops[i], stops[i + 1], t - i);
}

}  // namespace mvcs::core::render
