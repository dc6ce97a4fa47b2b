// The options every picture-making command shares (--size WxH and --view), and where
// their pictures go.
#pragma once

#include <string>

#include <CLI/CLI.hpp>

#include "core/render/Image.h"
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

// Before drawing: that a picture can be written to `path`. vcs::Error(NotFound) when its
// directory does not exist (it is not created), Error(BadInput) when it is a directory
// or its extension is not .png (any case): pictures are PNG only, so x.jpg is refused.
void check_image_path(const std::string& path);

// A path the user typed as a picture names it: relative to the current directory (an
// absolute path is made relative to it), never absolute, so that a saved picture says
// what it shows without the machine's directories.
std::string shown_path(const std::string& user_path);

// Writes `image` to `path` as a PNG, replacing it atomically (vcs::write_file_atomic).
// vcs::Error(Io) naming the file when it cannot.
void write_image(const std::string& path, const core::render::Image& image);

}  // namespace mvcs::commands
