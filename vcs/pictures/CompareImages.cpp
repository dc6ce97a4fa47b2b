#include "vcs/pictures/CompareImages.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/render/BitmapFont.h"
#include "core/render/Palette.h"
#include "vcs/history/ReadMeshAt.h"

namespace mvcs::vcs {
namespace {

using core::render::Image;
using core::render::Rgba;

constexpr int kMargin = 12, kGap = 4, kBar = 8, kText = 2;

Image blank(int width, int height) {
  Image img;
  img.width = width;
  img.height = height;
  img.rgba.assign(size_t(width) * size_t(height) * 4, 255);
  return img;
}

// The workflows' names with their colours, from (x, y) down.
void draw_names(Image& img, const WorkflowComparison& c, int x, int y) {
  const int row = core::render::text_height(kText) + 6;
  for (size_t w = 0; w < c.workflows.size(); ++w) {
    core::render::fill_rect(img, x, y + int(w) * row, x + 14, y + int(w) * row + 14, core::render::workflow_color(w));
    core::render::draw_text(img, x + 20, y + int(w) * row, c.workflows[w].ref, core::render::kDarkInk, kText);
  }
}

}  // namespace

Image heatmap_image(const WorkflowComparison& c, const std::vector<size_t>& cursors) {
  const auto& r = c.result;
  const size_t n = r.size(), k = c.workflows.size();
  const int cell = std::max(1, std::min(8, int(720 / std::max<size_t>(1, n))));
  const int side = int(n) * cell + int(k - 1) * kGap;
  const int origin = kMargin + kBar + 2;
  auto pos = [&](size_t row) { return origin + int(row) * cell + int(r.workflow_of(row)) * kGap; };
  double largest = 0;
  for (double d : r.distance) largest = std::max(largest, d);
  int name_width = 0;
  for (const auto& wf : c.workflows) name_width = std::max(name_width, core::render::text_width(wf.ref, kText));
  Image img = blank(origin + side + kMargin + 30 + 60 + name_width + kMargin, origin + side + kMargin);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j)
      core::render::fill_rect(img, pos(j), pos(i), pos(j) + cell, pos(i) + cell,
                              core::render::distance_color(largest > 0 ? r.at(i, j) / largest : 0));
  for (size_t w = 0; w < k; ++w) {
    int a = pos(r.first[w]), b = pos(r.first[w + 1] - 1) + cell;
    core::render::fill_rect(img, a, kMargin, b, kMargin + kBar, core::render::workflow_color(w));
    core::render::fill_rect(img, kMargin, a, kMargin + kBar, b, core::render::workflow_color(w));
  }
  const Rgba cursor{255, 255, 255, 255};
  for (size_t row : cursors) {
    if (row >= n) continue;
    int p = pos(row) + cell / 2;
    core::render::draw_line(img, origin, p, origin + side - 1, p, cursor);
    core::render::draw_line(img, p, origin, p, origin + side - 1, cursor);
  }
  // The scale: largest at the top, 0 at the bottom.
  const int sx = origin + side + kMargin;
  for (int y = 0; y < side; ++y)
    core::render::fill_rect(img, sx, origin + y, sx + 20, origin + y + 1,
                            core::render::distance_color(1.0 - double(y) / std::max(1, side - 1)));
  core::render::draw_text(img, sx + 26, origin, core::render::legend_number(largest), core::render::kDarkInk, kText);
  core::render::draw_text(img, sx + 26, origin + side - core::render::text_height(kText), "0",
                          core::render::kDarkInk, kText);
  draw_names(img, c, sx + 30 + 60 - 20, origin + side / 3);
  return img;
}

Image embed_image(const WorkflowComparison& c, const std::vector<std::array<double, 3>>& points) {
  const auto& r = c.result;
  const int panel = 460;
  int name_width = 0;
  for (const auto& wf : c.workflows) name_width = std::max(name_width, core::render::text_width(wf.ref, kText));
  const int caption = core::render::text_height(kText) + 8;
  Image img = blank(kMargin + 2 * panel + kMargin + kMargin + 20 + name_width + kMargin, kMargin + panel + caption + kMargin);
  for (int view = 0; view < 2; ++view) {
    const size_t ax = 0, ay = size_t(view + 1);
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const auto& p : points) {
      lo[0] = std::min(lo[0], p[ax]), hi[0] = std::max(hi[0], p[ax]);
      lo[1] = std::min(lo[1], p[ay]), hi[1] = std::max(hi[1], p[ay]);
    }
    double span = std::max({hi[0] - lo[0], hi[1] - lo[1], 1e-12});
    const int x0 = kMargin + view * (panel + kMargin), inner = panel - 20;
    auto at = [&](const std::array<double, 3>& p) {
      int x = x0 + 10 + int(std::lround((p[ax] - (lo[0] + hi[0]) / 2) / span * inner + inner / 2.0));
      int y = kMargin + 10 + int(std::lround(inner / 2.0 - (p[ay] - (lo[1] + hi[1]) / 2) / span * inner));
      return std::pair{x, y};
    };
    core::render::fill_rect(img, x0, kMargin, x0 + panel, kMargin + panel, {245, 245, 245, 255});
    for (size_t w = 0; w < c.workflows.size(); ++w) {
      Rgba line = core::render::blend(core::render::workflow_color(w), core::render::kBackgroundWhite, 0.45);
      for (size_t i = r.first[w] + 1; i < r.first[w + 1]; ++i) {
        auto [xa, ya] = at(points[i - 1]);
        auto [xb, yb] = at(points[i]);
        core::render::draw_line(img, xa, ya, xb, yb, line);
      }
    }
    for (size_t w = 0; w < c.workflows.size(); ++w)
      for (size_t i = r.first[w]; i < r.first[w + 1]; ++i) {
        auto [x, y] = at(points[i]);
        int s = i == r.first[w] ? 4 : 2;
        if (i == r.first[w]) core::render::fill_rect(img, x - s - 1, y - s - 1, x + s + 2, y + s + 2, core::render::kDarkInk);
        core::render::fill_rect(img, x - s, y - s, x + s + 1, y + s + 1, core::render::workflow_color(w));
      }
    core::render::draw_text(img, x0 + 4, kMargin + panel + 4, view == 0 ? "axes 1 and 2" : "axes 1 and 3",
                            core::render::kDarkInk, kText);
  }
  draw_names(img, c, kMargin + 2 * panel + 2 * kMargin, kMargin + 20);
  return img;
}

Image finals_image(Repository& repo, const WorkflowComparison& c, const core::render::RenderOptions& options) {
  const auto& labels = c.result.labels.label;
  std::set<uint32_t> reference(labels[0].back().begin(), labels[0].back().end());
  std::vector<std::shared_ptr<const core::Mesh>> meshes;
  std::vector<core::render::Panel> panels;
  for (size_t w = 0; w < c.workflows.size(); ++w) {
    meshes.push_back(read_mesh_at(repo, c.workflows[w].commits.back(), c.path));
    core::render::Panel p;
    p.mesh = meshes.back().get();
    for (uint32_t l : labels[w].back())
      p.face_colors.push_back(reference.count(l) ? core::render::label_color(l) : core::render::kUnmatchedDarkRed);
    p.caption = c.workflows[w].ref;
    panels.push_back(std::move(p));
  }
  return core::render::render(panels, {{core::render::kUnmatchedDarkRed, "no correspondence in " + c.workflows[0].ref}},
                              options);
}

}  // namespace mvcs::vcs
