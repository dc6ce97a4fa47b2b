#include "vcs/pictures/BlameImage.h"

#include <algorithm>
#include <cmath>

#include "core/render/Palette.h"
#include "objects/SignatureDate.h"
#include "vcs/pictures/PictureTitle.h"

namespace mvcs::vcs {
using core::render::Rgba;

BlameColors blame_colors(const Blame& b, size_t max_legend) {
  BlameColors out;
  size_t n = b.commits.size();
  if (n == 0) return out;
  size_t bins = std::max<size_t>(1, std::min(n, max_legend));
  // Bin k holds commits [first[k], first[k+1]).
  std::vector<size_t> first(bins + 1), bin_of(n);
  for (size_t k = 0; k <= bins; ++k) first[k] = k * n / bins;
  std::vector<Rgba> color(n);
  double last_step = double(std::max<size_t>(1, b.history_steps - 1));
  for (size_t k = 0; k < bins; ++k) {
    size_t lo = first[k], hi = first[k + 1];
    double mid = (double(b.commits[lo].step) + double(b.commits[hi - 1].step)) / 2;
    Rgba c = core::render::age_color(b.history_steps > 1 ? mid / last_step : 0.0);
    size_t faces = 0;
    for (size_t i = lo; i < hi; ++i) {
      color[i] = c;
      faces += b.commits[i].faces;
    }
    const BlameCommit& a = b.commits[lo];
    std::string label;
    if (hi - lo == 1) {
      label = a.id.short_hex(7) + " " + objects::format_short_date(a.commit.author) + " " + printable_line(a.commit.message, 28) + " (" +
              std::to_string(faces) + (faces == 1 ? " face)" : " faces)");
    } else {
      const BlameCommit& z = b.commits[hi - 1];
      label = objects::format_short_date(a.commit.author) + ".." + objects::format_short_date(z.commit.author) + " " +
              a.id.short_hex(7) + ".." + z.id.short_hex(7) + " (" + std::to_string(hi - lo) + " commits, " +
              std::to_string(faces) + (faces == 1 ? " face)" : " faces)");
    }
    out.legend.push_back({c, label});
  }
  out.face_colors.reserve(b.face_commit.size());
  for (uint32_t ci : b.face_commit) out.face_colors.push_back(color[ci]);
  return out;
}

core::render::Image render_blame(const Blame& b, const BlameImageOptions& o) {
  BlameColors colors = blame_colors(b, o.max_legend);
  core::render::Panel panel;
  panel.mesh = b.mesh.get();
  panel.face_colors = std::move(colors.face_colors);
  panel.shaded = false;  // the colour is the commit's; edges still show the shape
  core::render::RenderOptions ro = o.render;
  ro.title = {"blame of " + printable_line(o.label.empty() ? b.path : o.label, 60) + " at " + b.revision.short_hex(7) + ", " +
                  core::render::view_name(ro.view),
              "each face in the colour of the commit that last made it, oldest dark, newest light"};
  return core::render::render({panel}, colors.legend, ro);
}

}  // namespace mvcs::vcs
