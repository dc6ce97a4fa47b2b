// An OSMesa context current on the calling thread, drawing into its own RGBA buffer.
//
// Owns the context and the colour buffer (4 bytes a pixel, 24-bit depth buffer inside
// OSMesa). The constructor makes it current; the destructor releases and destroys it, so
// the context lives exactly as long as one render() call. Throws RenderError when OSMesa
// cannot make a context or bind the buffer. Not copyable; one per thread at a time.
#pragma once

#include <cstdint>
#include <vector>

#include "core/render/Image.h"

namespace mvcs::core::render {

class OsMesaContext {
 public:
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // Waits for drawing to finish and returns the buffer with row 0 at the top.
  Image read_pixels();

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque so callers need no osmesa.h
  int width_, height_;
  std::vector<std::uint8_t> buffer_;  // OSMesa's rows, bottom row first
};

}  // namespace mvcs::core::render
