#include "core/render/Image.h"

#include <png.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

namespace mvcs::core::render {

Rgba blend(Rgba from, Rgba to, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto mixc = [&](uint8_t x, uint8_t y) { return static_cast<uint8_t>(std::lround(x + (y - x) * t)); };
  return {mixc(from.r, to.r), mixc(from.g, to.g), mixc(from.b, to.b), 255};
}

Rgba Image::at(int x, int y) const {
  const std::uint8_t* p = &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
  return Rgba{p[0], p[1], p[2], p[3]};
}

void Image::set(int x, int y, Rgba c) {
  std::uint8_t* p = &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4];
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
  p[3] = c.a;
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const {
    if (f) std::fclose(f);
  }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors through a callback that must not return; throwing a C++
// exception through libpng's C frames is what its own C++ users do (it is built with
// -fexceptions on Debian), and the message keeps the reason.
[[noreturn]] void png_error_to_exception(png_structp, png_const_charp message) {
  throw std::runtime_error(message ? message : "libpng error");
}
void png_warning_ignored(png_structp, png_const_charp) {}

void append_to_string(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void no_flush(png_structp) {}

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 || image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
    throw std::invalid_argument("cannot encode an image of " + std::to_string(image.width) + "x" +
                                std::to_string(image.height) + " pixels with " + std::to_string(image.rgba.size()) +
                                " bytes as PNG");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, png_error_to_exception,
                                            png_warning_ignored);
  if (!png) throw std::runtime_error("cannot create a PNG writer");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp* png;
    png_infop* info;
    ~Guard() { png_destroy_write_struct(png, info); }
  } guard{&png, &info};
  if (!info) throw std::runtime_error("cannot create a PNG writer");
  std::string bytes;
  png_set_write_fn(png, &bytes, append_to_string, no_flush);
  png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGBA,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  // Renders are mostly flat colour: a fast level compresses them nearly as well.
  png_set_compression_level(png, 3);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y)
    png_write_row(png, const_cast<png_bytep>(&image.rgba[size_t(y) * size_t(image.width) * 4]));
  png_write_end(png, nullptr);
  return bytes;
}

Image read_png(const std::filesystem::path& path) {
  File f(std::fopen(path.c_str(), "rb"));
  if (!f) throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
  png_byte sig[8];
  if (std::fread(sig, 1, 8, f.get()) != 8 || png_sig_cmp(sig, 0, 8) != 0)
    throw std::runtime_error(path.string() + ": not a PNG file");
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, png_error_to_exception,
                                           png_warning_ignored);
  if (!png) throw std::runtime_error("cannot create a PNG reader");
  png_infop info = png_create_info_struct(png);
  struct Guard {
    png_structp* png;
    png_infop* info;
    ~Guard() { png_destroy_read_struct(png, info, nullptr); }
  } guard{&png, &info};
  try {
    if (!info) throw std::runtime_error("cannot create a PNG reader");
    png_init_io(png, f.get());
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    int bit_depth = png_get_bit_depth(png, info);
    int color_type = png_get_color_type(png, info);
    if (bit_depth != 8 || (color_type != PNG_COLOR_TYPE_RGB && color_type != PNG_COLOR_TYPE_RGBA))
      throw std::runtime_error("only 8-bit RGB and RGBA PNGs are supported (bit depth " + std::to_string(bit_depth) +
                               ", colour type " + std::to_string(color_type) + ")");
    if (png_get_interlace_type(png, info) != PNG_INTERLACE_NONE) throw std::runtime_error("interlaced PNGs are not supported");
    if (color_type == PNG_COLOR_TYPE_RGB) png_set_filler(png, 0xFF, PNG_FILLER_AFTER);
    png_read_update_info(png, info);
    Image image;
    image.width = int(png_get_image_width(png, info));
    image.height = int(png_get_image_height(png, info));
    if (png_get_rowbytes(png, info) != size_t(image.width) * 4) throw std::runtime_error("unexpected row size");
    image.rgba.resize(size_t(image.width) * size_t(image.height) * 4);
    for (int y = 0; y < image.height; ++y) png_read_row(png, &image.rgba[size_t(y) * size_t(image.width) * 4], nullptr);
    png_read_end(png, nullptr);
    return image;
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": cannot read PNG: " + e.what());
  }
}

Image contact_sheet(const std::vector<Image>& images, int columns, int cell_width, int cell_height) {
  if (columns <= 0 || cell_width <= 0 || cell_height <= 0)
    throw std::invalid_argument("contact_sheet: columns and cell sizes must be positive");
  int n = int(images.size());
  int cols = std::max(1, std::min(columns, n));
  int rows = std::max(1, (n + cols - 1) / cols);
  Image sheet;
  sheet.width = cols * cell_width;
  sheet.height = rows * cell_height;
  sheet.rgba.assign(size_t(sheet.width) * size_t(sheet.height) * 4, 255);
  for (int i = 0; i < n; ++i) {
    const Image& src = images[size_t(i)];
    if (src.width <= 0 || src.height <= 0) continue;
    // Fit keeping aspect; never scale up, so small images stay crisp.
    double s = std::min({double(cell_width) / src.width, double(cell_height) / src.height, 1.0});
    int w = std::max(1, int(src.width * s)), h = std::max(1, int(src.height * s));
    int ox = (i % cols) * cell_width + (cell_width - w) / 2;
    int oy = (i / cols) * cell_height + (cell_height - h) / 2;
    // Box filter: each destination pixel averages the source pixels its footprint covers.
    for (int y = 0; y < h; ++y) {
      int y0 = int(double(y) * src.height / h), y1 = std::max(y0 + 1, int(double(y + 1) * src.height / h));
      for (int x = 0; x < w; ++x) {
        int x0 = int(double(x) * src.width / w), x1 = std::max(x0 + 1, int(double(x + 1) * src.width / w));
        unsigned sum[4] = {0, 0, 0, 0};
        for (int sy = y0; sy < y1; ++sy)
          for (int sx = x0; sx < x1; ++sx) {
            const std::uint8_t* p = &src.rgba[(size_t(sy) * size_t(src.width) + size_t(sx)) * 4];
            for (int c = 0; c < 4; ++c) sum[c] += p[c];
          }
        unsigned count = unsigned((y1 - y0) * (x1 - x0));
        // Composite over the white sheet so transparent renders stay readable.
        unsigned a = (sum[3] + count / 2) / count;
        Rgba out;
        auto channel = [&](unsigned s) {
          unsigned v = (s + count / 2) / count;
          return std::uint8_t((v * a + 255 * (255 - a) + 127) / 255);
        };
        out.r = channel(sum[0]);
        out.g = channel(sum[1]);
        out.b = channel(sum[2]);
        out.a = 255;
        sheet.set(ox + x, oy + y, out);
      }
    }
  }
  return sheet;
}

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgba c) {
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) img.set(x, y, c);
}

void paste(Image& dst, const Image& src, int y0) {
  for (int y = std::max(0, -y0); y < src.height && y0 + y < dst.height; ++y)
    std::copy_n(&src.rgba[size_t(y) * size_t(src.width) * 4], size_t(std::min(src.width, dst.width)) * 4,
                &dst.rgba[(size_t(y0 + y) * size_t(dst.width)) * 4]);
}

void draw_line(Image& img, int x0, int y0, int x1, int y1, Rgba c) {
  int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0), sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1, err = dx + dy;
  for (;;) {
    if (x0 >= 0 && y0 >= 0 && x0 < img.width && y0 < img.height) img.set(x0, y0, c);
    if (x0 == x1 && y0 == y1) return;
    int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

}  // namespace mvcs::core::render
