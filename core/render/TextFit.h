// Fitting a label into a width of pixels in the built-in font (BitmapFont.h): cut short
// with "..", or wrapped at spaces onto a few lines; and drawing it with its box recorded.
// Pictures use these so that no label runs past the canvas or into its neighbour.
#pragma once

#include <string>
#include <vector>

#include "core/render/Image.h"
#include "core/render/Renderer.h"

namespace mvcs::core::render {

// `text` if it fits in `room` pixels at `scale`, else as many leading characters as fit
// followed by ".." (empty when not even ".." fits).
std::string fit_text(const std::string& text, int room, int scale);

// `text` broken at spaces into lines of at most `room` pixels, at most `max_lines` (at
// least 1) of them; a word wider than `room`, or what is left for the last line, is cut
// with "..". Empty text gives no lines.
std::vector<std::string> wrap_text(const std::string& text, int room, int scale, int max_lines);

// Draws `text` with its top-left corner at (x, y) and, when `boxes` is set, records its
// box there moved down by `box_dy` (where the caller pastes `image` into a larger one;
// RenderOptions::text_boxes). Empty text draws and records nothing.
void put_text(Image& image, int x, int y, const std::string& text, Rgba ink, int scale, std::vector<TextBox>* boxes,
              int box_dy = 0);

}  // namespace mvcs::core::render
