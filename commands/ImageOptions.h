// The options every picture-making command shares: --size WxH and --view.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/render/Renderer.h"

namespace mvcs::commands {

struct ImageOptions {
  std::string size = "1024x768";
  std::string view = "iso";
};

// Adds --size and --view to `app`.
void add_image_options(CLI::App& app, ImageOptions& o);

// The render options they name. Throws CLI::ValidationError for a malformed size
// (not WxH, or a side outside 1..8192) or an unknown view.
core::render::RenderOptions render_options(const ImageOptions& o);

}  // namespace mvcs::commands
