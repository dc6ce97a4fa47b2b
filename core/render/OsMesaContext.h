// An OSMesa context current on the calling thread, drawing into its own RGBA buffer.
//
// Owns the context and the colour buffer (4 bytes a pixel, 24-bit depth buffer inside
// OSMesa). The constructor loads libOSMesa if no picture was drawn yet (osmesa()) and
// makes the context current; the destructor releases and destroys it, so the context
// lives exactly as long as one render() call. Throws RenderUnavailable when libOSMesa
// cannot be loaded and RenderError when OSMesa cannot make a context or bind the buffer.
// Not copyable; one per thread at a time.
#pragma once

#include <cstdint>
#include <vector>

#include "core/render/Image.h"

namespace mvcs::core::render {

struct OsMesaLibrary;

class OsMesaContext {
 public:
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  // The GL entry points to draw with while this context is current.
  const OsMesaLibrary& gl() const { return gl_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // Waits for drawing to finish and returns the buffer with row 0 at the top.
  Image read_pixels();

 private:
  const OsMesaLibrary& gl_;
  void* context_ = nullptr;  // OSMesaContext, kept opaque so callers need no osmesa.h
  int width_, height_;
  std::vector<std::uint8_t> buffer_;  // OSMesa's rows, bottom row first
};

}  // namespace mvcs::core::render
