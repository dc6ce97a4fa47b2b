// An 8-bit RGBA raster and its PNG encoding.
#pragma once

#include <cstdint>
#include <filesystem>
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

// Writes an 8-bit RGBA PNG through a temporary file and a rename, so a reader never
// sees half an image. Throws std::runtime_error with the path and the reason.
void write_png(const std::filesystem::path& path, const Image& image);

// Reads a PNG written by write_png (or any 8-bit RGB/RGBA PNG); for tests and contact
// sheets. Throws std::runtime_error on anything else.
Image read_png(const std::filesystem::path& path);

// Tiles images left to right, top to bottom, `columns` per row, each cell scaled down
// to fit cell_width x cell_height keeping aspect, on a white background.
Image contact_sheet(const std::vector<Image>& images, int columns, int cell_width, int cell_height);

}  // namespace mvcs::core::render
