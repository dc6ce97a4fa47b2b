#include "core/render/OsMesaContext.h"

#include <cstring>
#include <string>

#include "core/render/OsMesaLibrary.h"
#include "core/render/Renderer.h"

namespace mvcs::core::render {

OsMesaContext::OsMesaContext(int width, int height)
    : gl_(osmesa()), width_(width), height_(height), buffer_(size_t(width) * size_t(height) * 4) {
  OSMesaContext ctx = gl_.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx) throw RenderError("cannot create an OSMesa context (RGBA, 24-bit depth)");
  if (!gl_.OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    gl_.OSMesaDestroyContext(ctx);
    throw RenderError("cannot bind a " + std::to_string(width) + "x" + std::to_string(height) +
                      " buffer to the OSMesa context");
  }
  context_ = ctx;
}

OsMesaContext::~OsMesaContext() {
  // Release the thread's binding before destroying, so no dangling current context stays.
  gl_.OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  gl_.OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

Image OsMesaContext::read_pixels() {
  gl_.glFinish();
  Image image;
  image.width = width_;
  image.height = height_;
  image.rgba.resize(buffer_.size());
  size_t row = size_t(width_) * 4;
  for (int y = 0; y < height_; ++y)
    std::memcpy(&image.rgba[size_t(y) * row], &buffer_[size_t(height_ - 1 - y) * row], row);
  return image;
}

}  // namespace mvcs::core::render
