#include <charconv>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands/Commands.h"
#include "commands/ImageOptions.h"
#include "commands/JsonWriter.h"
#include "commands/UserPaths.h"
#include "objects/SignatureDate.h"
#include "vcs/history/Blame.h"
#include "vcs/pictures/BlameImage.h"
#include "vcs/base/Error.h"

namespace mvcs::commands {
namespace {

using vcs::Error;
using vcs::ErrorCode;

void parse_size(const std::string& size, core::render::RenderOptions& o) {
  size_t x = size.find_first_of("xX");
  int w = 0, h = 0;
  bool ok = x != std::string::npos;
  if (ok) {
    auto r1 = std::from_chars(size.data(), size.data() + x, w);
    auto r2 = std::from_chars(size.data() + x + 1, size.data() + size.size(), h);
    ok = r1.ec == std::errc() && r1.ptr == size.data() + x && r2.ec == std::errc() &&
         r2.ptr == size.data() + size.size() && w >= 1 && h >= 1 && w <= 8192 && h <= 8192;
  }
  if (!ok) throw Error(ErrorCode::BadInput, "bad --size '" + size + "': expected WxH, e.g. 1024x768 (1 to 8192 a side)");
  o.width = w;
  o.height = h;
}

std::string coord(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

}  // namespace

int cmd_blame(Args& a) {
  CLI::App app{"Show, for each face of the mesh at PATH in REV (default HEAD), the commit that last added "
               "that exact face: a table grouped by commit, --json per face, or --image coloured by age.",
               "blame"};
  std::string path, rev = "HEAD", image, size = "1024x768", view_name = "iso";
  bool quiet = false, json = false;
  app.add_option("path", path, "The mesh file")->required();
  app.add_option("revision", rev, "Blame the version in this revision (default HEAD)");
  app.add_flag("--json", json, "Print {\"faces\":[{\"face\":i,\"commit\":id},...]} (docs/json.md)");
  app.add_option("--image", image, "Write a PNG with faces coloured by commit age and a legend");
  app.add_option("--size", size, "Image size WxH (default 1024x768)");
  app.add_option("--view", view_name, "Camera: front, side, top or iso (default)");
  add_quiet(app, quiet);
  return run_command(app, a, [&] {
    auto repo = open_here();
    if (!a.after_dashdash.empty()) throw Error(ErrorCode::BadInput, "usage: mvcs blame PATH [REV]");
    vcs::BlameImageOptions io;
    if (!image.empty()) {
      parse_size(size, io.render);
      auto view = core::render::parse_view(view_name);
      if (!view) throw Error(ErrorCode::BadInput, "unknown view '" + view_name + "' (use front, side, top or iso)");
      io.render.view = *view;
      io.label = shown_path(path);
      check_image_path(image);
    }
    vcs::Blame b = vcs::blame(repo, repo_paths(repo, {path})[0], rev);
    if (!image.empty()) {
      write_image(image, vcs::render_blame(b, io));
    }
    if (json) {
      JsonWriter w;
      w.begin_object().key("faces").begin_array();
      for (size_t f = 0; f < b.face_commit.size(); ++f)
        w.begin_object().field("face", uint64_t(f)).field("commit", b.commits[b.face_commit[f]].id.hex()).end_object();
      w.end_array().end_object();
      std::cout << w.str() << "\n";
      return kOk;
    }
    if (quiet) return kOk;
    if (!image.empty()) std::cout << "wrote " << image << " (" << io.render.width << "x" << io.render.height << ")\n";
    std::cout << b.path << " at " << b.revision.short_hex(7) << ": " << b.face_commit.size() << " faces from "
              << b.commits.size() << (b.commits.size() == 1 ? " commit" : " commits") << " (" << b.history_steps
              << " commits changed it)\n";
    // Newest first, like log.
    for (auto it = b.commits.rbegin(); it != b.commits.rend(); ++it) {
      const vcs::BlameCommit& c = *it;
      std::string subject = c.commit.message.substr(0, c.commit.message.find('\n'));
      std::printf("%s %-16.16s %s %7zu faces  [%s %s %s]..[%s %s %s]  %s\n", c.id.short_hex(7).c_str(),
                  c.commit.author.name.c_str(), format_date(c.commit.author).c_str(), c.faces, coord(c.box.lo[0]).c_str(),
                  coord(c.box.lo[1]).c_str(), coord(c.box.lo[2]).c_str(), coord(c.box.hi[0]).c_str(), coord(c.box.hi[1]).c_str(),
                  coord(c.box.hi[2]).c_str(), subject.c_str());
    }
    std::fflush(stdout);
    return kOk;
  });
}

}  // namespace mvcs::commands
