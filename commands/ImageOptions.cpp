#include "commands/ImageOptions.h"

#include <cctype>
#include <charconv>
#include <filesystem>

#include "vcs/base/AtomicFile.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {

void add_image_options(CLI::App& app, ImageOptions& o) {
  app.add_option("--size", o.size, "Image size in pixels, WxH")->capture_default_str();
  app.add_option("--view", o.view, "Camera: front (along -Z), side (along -X), top (down -Y) or iso")
      ->capture_default_str();
}

core::render::RenderOptions render_options(const ImageOptions& o) {
  core::render::RenderOptions r;
  auto x = o.size.find('x');
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    auto [pw, ew] = std::from_chars(o.size.data(), o.size.data() + x, w);
    auto [ph, eh] = std::from_chars(o.size.data() + x + 1, o.size.data() + o.size.size(), h);
    ok = ew == std::errc{} && eh == std::errc{} && pw == o.size.data() + x && ph == o.size.data() + o.size.size();
  }
  if (!ok || w < 1 || h < 1 || w > 8192 || h > 8192)
    throw CLI::ValidationError("--size", "bad --size '" + o.size + "': expected WxH, e.g. 1024x768, with 1 to 8192 pixels a side");
  r.width = w;
  r.height = h;
  auto view = core::render::parse_view(o.view);
  if (!view) throw CLI::ValidationError("--view", "unknown view '" + o.view + "' (use front, side, top or iso)");
  r.view = *view;
  return r;
}

void check_image_path(const std::string& path) {
  std::filesystem::path out(path);
  std::error_code ec;
  if (out.has_parent_path() && !std::filesystem::is_directory(out.parent_path(), ec))
    throw vcs::Error(vcs::ErrorCode::NotFound,
                     "cannot write '" + path + "': no directory '" + out.parent_path().string() + "'");
  if (std::filesystem::is_directory(out, ec))
    throw vcs::Error(vcs::ErrorCode::BadInput, "cannot write '" + path + "': it is a directory");
  // The bytes are PNG whatever the name says, so a name that promises another format
  // would be a lie that image viewers and pipelines trip over later.
  std::string ext = out.extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".png")
    throw vcs::Error(vcs::ErrorCode::BadInput, "cannot write '" + path + "': pictures are PNG only (name it " +
                                                   std::filesystem::path(out).replace_extension(".png").string() + ")");
}

std::string shown_path(const std::string& user_path) {
  std::filesystem::path p(user_path);
  if (!p.is_absolute()) return p.lexically_normal().generic_string();
  std::error_code ec;
  std::filesystem::path here = std::filesystem::current_path(ec);
  return (ec ? p.filename() : p.lexically_proximate(here)).generic_string();
}

void write_image(const std::string& path, const core::render::Image& image) {
  vcs::write_file_atomic(path, core::render::encode_png(image));
}

}  // namespace mvcs::commands
