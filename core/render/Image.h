// An 8-bit RGBA raster and its PNG encoding.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace mvcs::core::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend bool operator==(const Rgba&, const Rgba&) = default;
};

// `from` moved towards `to` by t (clamped to 0..1), per channel; opaque.
Rgba blend(Rgba from, Rgba to, double t);

// Row 0 is the top row; pixels are row-major, 4 bytes each.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  Rgba at(int x, int y) const;
  void set(int x, int y, Rgba c);
};

// Fills [x0, x1) x [y0, y1), clipped to the image.
void fill_rect(Image& image, int x0, int y0, int x1, int y1, Rgba c);
// Copies `src` into `dst` with its top-left corner at (0, y0), clipped to `dst`.
void paste(Image& dst, const Image& src, int y0);
// A one-pixel line from (x0, y0) to (x1, y1) (Bresenham), clipped to the image.
void draw_line(Image& image, int x0, int y0, int x1, int y1, Rgba c);

// The bytes of an 8-bit RGBA PNG of `image`. Writing them is the caller's: mvcs replaces
// files in one place, vcs::write_file_atomic (vcs/base/AtomicFile.h). Throws
// std::invalid_argument when the pixel array does not match the size, std::runtime_error
// when libpng fails.
std::string encode_png(const Image& image);

// Reads a PNG file (any 8-bit RGB/RGBA PNG, as encode_png makes); for tests. Throws
// std::runtime_error with the path on anything else.
Image read_png(const std::filesystem::path& path);

// Tiles images left to right, top to bottom, `columns` per row, each cell scaled down
// to fit cell_width x cell_height keeping aspect, on a white background.
Image contact_sheet(const std::vector<Image>& images, int columns, int cell_width, int cell_height);

}  // namespace mvcs::core::render
