// A built-in 5x8 bitmap font for captions and legends (printable ASCII, 32..126).
//
// Glyphs are 5 columns by 8 rows (7 above the baseline, 1 for descenders), advanced 6
// columns apart, each font pixel drawn as a scale x scale block. Other bytes draw as '?'.
// Drawing clips to the image.
#pragma once

#include <string_view>

#include "core/render/Image.h"

namespace mvcs::core::render {

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 8, kGlyphAdvance = 6;

// Width and height in pixels of `text` drawn at `scale` (no trailing gap).
int text_width(std::string_view text, int scale);
inline int text_height(int scale) { return kGlyphHeight * scale; }

// Draws `text` with its top-left corner at (x, y), opaque, in `color`.
void draw_text(Image& image, int x, int y, std::string_view text, Rgba color, int scale);

}  // namespace mvcs::core::render
