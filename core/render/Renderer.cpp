#include "core/render/Renderer.h"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/render/BitmapFont.h"
#include "core/render/OsMesaContext.h"
#include "core/render/OsMesaLibrary.h"
#include "core/render/PanelGeometry.h"
#include "core/render/ViewBasis.h"

namespace mvcs::core::render {

std::string legend_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}


std::optional<View> parse_view(std::string_view name) {
  if (name == "front") return View::front;
  if (name == "side") return View::side;
  if (name == "top") return View::top;
  if (name == "iso") return View::iso;
  return std::nullopt;
}

namespace {

constexpr int kMaxSide = 8192;      // pixels; OSMesa's own limit is larger, memory is not
constexpr int kSwatch = 14;         // legend swatch side, pixels
constexpr int kLegendRow = 20;      // legend line pitch, pixels
constexpr int kLegendPad = 6;
// Edges fade in between these typical on-screen side lengths (final pixels): below the
// first a wireframe would only darken the surface.
constexpr double kEdgesInvisible = 2.5, kEdgesOpaque = 8.0;

struct Rect {
  double x0, y0, x1, y1;  // final-image pixels, y down
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
};

// The light comes from over the viewer's left shoulder: a pure headlight would give
// every face turned towards the camera the same brightness.
std::array<double, 3> light_direction(const ViewBasis& b) {
  std::array<double, 3> l;
  for (int k = 0; k < 3; ++k) l[k] = b.back[k] + 0.45 * b.up[k] - 0.3 * b.right[k];
  double n = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  for (double& x : l) x /= n;
  return l;
}

Image downsample(const Image& src, int k) {
  if (k == 1) return src;
  Image out;
  out.width = src.width / k;
  out.height = src.height / k;
  out.rgba.resize(size_t(out.width) * size_t(out.height) * 4);
  unsigned n = unsigned(k * k);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      unsigned sum[4] = {0, 0, 0, 0};
      for (int dy = 0; dy < k; ++dy) {
        const std::uint8_t* p = &src.rgba[(size_t(y * k + dy) * size_t(src.width) + size_t(x * k)) * 4];
        for (int dx = 0; dx < k; ++dx)
          for (int c = 0; c < 4; ++c) sum[c] += p[4 * dx + c];
      }
      std::uint8_t* o = &out.rgba[(size_t(y) * size_t(out.width) + size_t(x)) * 4];
      for (int c = 0; c < 4; ++c) o[c] = std::uint8_t((sum[c] + n / 2) / n);
    }
  return out;
}

void frame_rect(Image& img, int x0, int y0, int x1, int y1, Rgba c) {
  fill_rect(img, x0, y0, x1, y0 + 1, c);
  fill_rect(img, x0, y1 - 1, x1, y1, c);
  fill_rect(img, x0, y0, x0 + 1, y1, c);
  fill_rect(img, x1 - 1, y0, x1, y1, c);
}

struct LegendBox {
  int width = 0, height = 0;
};

LegendBox legend_size(const std::vector<LegendEntry>& legend, int text_scale) {
  LegendBox b;
  if (legend.empty()) return b;
  int label = 0;
  for (const auto& e : legend) label = std::max(label, text_width(e.label, text_scale));
  b.width = kLegendPad + kSwatch + kLegendPad + label + kLegendPad;
  b.height = kLegendPad + int(legend.size()) * kLegendRow - (kLegendRow - kSwatch) + kLegendPad;
  return b;
}

void draw_legend(Image& img, const std::vector<LegendEntry>& legend, int x, int y, const RenderOptions& o,
                 int text_scale) {
  LegendBox b = legend_size(legend, text_scale);
  if (!b.width) return;
  Rgba bg = o.background;
  bg.a = 255;
  Rgba ink = ink_on(bg);
  fill_rect(img, x, y, x + b.width, y + b.height, bg);
  frame_rect(img, x, y, x + b.width, y + b.height, ink);
  for (size_t i = 0; i < legend.size(); ++i) {
    int ry = y + kLegendPad + int(i) * kLegendRow;
    int sx = x + kLegendPad;
    Rgba sw = legend[i].color;
    sw.a = 255;
    fill_rect(img, sx, ry, sx + kSwatch, ry + kSwatch, sw);
    frame_rect(img, sx, ry, sx + kSwatch, ry + kSwatch, ink);
    int ty = ry + (kSwatch - text_height(text_scale)) / 2 + 1;
    draw_text(img, sx + kSwatch + kLegendPad, ty, legend[i].label, ink, text_scale);
  }
}

}  // namespace

Image render(const std::vector<Panel>& panels, const std::vector<LegendEntry>& legend, const RenderOptions& o) {
  if (o.width <= 0 || o.height <= 0 || o.width > kMaxSide || o.height > kMaxSide)
    throw RenderError("image size " + std::to_string(o.width) + "x" + std::to_string(o.height) +
                      " is outside 1x1 to " + std::to_string(kMaxSide) + "x" + std::to_string(kMaxSide));
  int ss = std::clamp(o.supersample, 1, 4);
  while (ss > 1 && (o.width * ss > kMaxSide || o.height * ss > kMaxSide)) --ss;

  ViewBasis basis = view_basis(o.view);
  std::array<double, 3> light = light_direction(basis);
  std::vector<PanelGeometry> geometry;
  geometry.reserve(panels.size());
  for (const Panel& p : panels) geometry.push_back(build_faces(p, basis, light));

  // Lay the panels out in mesh units: left to right, box centres on the line y = 0.
  double widest = 0, tallest = 0;
  for (const auto& g : geometry) widest = std::max(widest, g.box.extent()[0]);
  double gap = std::max(0.0, o.gap) * widest;
  std::vector<double> slot_width(panels.size()), slot_centre(panels.size());
  double cursor = 0;
  for (size_t i = 0; i < geometry.size(); ++i) {
    // An empty panel keeps a slot as wide as the widest one, so the others do not move.
    slot_width[i] = geometry[i].box.empty() ? widest : geometry[i].box.extent()[0];
    if (i) cursor += gap;
    slot_centre[i] = cursor + slot_width[i] / 2;
    cursor += slot_width[i];
    tallest = std::max(tallest, geometry[i].box.extent()[1]);
  }
  double total_w = cursor, total_h = tallest;

  // The pixel region the panels may fill: inside a margin, above the captions, and clear
  // of the legend (beside it or below it, whichever leaves the larger scale).
  // Font pixels per glyph pixel: 2 for readability, 1 on thumbnails.
  int text_scale = std::min(o.width, o.height) < 320 ? 1 : 2;
  bool captions = std::any_of(panels.begin(), panels.end(), [](const Panel& p) { return !p.caption.empty(); });
  double margin = std::max(8.0, 0.04 * std::min(o.width, o.height));
  double caption_band = captions ? text_height(text_scale) + 10.0 : 0.0;
  LegendBox lb = legend_size(legend, text_scale);
  int legend_x = int(std::min(margin, 10.0)), legend_y = legend_x;
  Rect full{margin, margin, o.width - margin, o.height - margin - caption_band};
  auto scale_of = [&](const Rect& r) {
    if (r.w() <= 1 || r.h() <= 1) return 0.0;
    double sx = total_w > 0 ? r.w() / total_w : INFINITY, sy = total_h > 0 ? r.h() / total_h : INFINITY;
    double s = std::min(sx, sy);
    return std::isfinite(s) ? s : 1.0;
  };
  Rect region = full;
  if (lb.width) {
    Rect below = full, beside = full;
    below.y0 = std::max(full.y0, legend_y + lb.height + margin / 2);
    beside.x0 = std::max(full.x0, legend_x + lb.width + margin / 2);
    region = scale_of(below) >= scale_of(beside) ? below : beside;
    if (scale_of(region) <= 0) region = full;  // a legend taller than the image: overlap it
  }
  double scale = scale_of(region);
  if (scale <= 0) scale = 1;
  double origin_x = (region.x0 + region.x1) / 2 - total_w * scale / 2;  // pixel x of layout x = 0
  double line_y = (region.y0 + region.y1) / 2;                           // pixel y of layout y = 0

  // Depth range over all panels, in pixels like x and y so the ortho box is isotropic.
  double zmin = -1, zmax = 1;
  for (const auto& g : geometry)
    if (!g.box.empty()) {
      zmin = std::min(zmin, g.box.lo[2] * scale - 1);
      zmax = std::max(zmax, g.box.hi[2] * scale + 1);
    }

  int W = o.width * ss, H = o.height * ss;
  Image big;
  {
    OsMesaContext ctx(W, H);
    const OsMesaLibrary& gl = ctx.gl();
    gl.glViewport(0, 0, W, H);
    gl.glClearColor(o.background.r / 255.0f, o.background.g / 255.0f, o.background.b / 255.0f, o.background.a / 255.0f);
    gl.glClearDepth(1.0);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.glMatrixMode(GL_PROJECTION);
    gl.glLoadIdentity();
    // Final-image pixels with y up; eye z = view z (towards the viewer).
    gl.glOrtho(0, o.width, 0, o.height, -zmax, -zmin);
    gl.glDisable(GL_LIGHTING);  // lit on the CPU: one shade per face, two-sided
    gl.glDisable(GL_CULL_FACE);
    gl.glEnable(GL_DEPTH_TEST);
    gl.glDepthFunc(GL_LEQUAL);
    gl.glShadeModel(GL_SMOOTH);  // interpolates vertex colours; flat faces have equal corners
    gl.glEnableClientState(GL_VERTEX_ARRAY);
    for (size_t i = 0; i < geometry.size(); ++i) {
      const PanelGeometry& g = geometry[i];
      if (g.box.empty()) continue;
      gl.glMatrixMode(GL_MODELVIEW);
      gl.glLoadIdentity();
      double cx = origin_x + slot_centre[i] * scale, cy = line_y;
      double bx = (g.box.lo[0] + g.box.hi[0]) / 2, by = (g.box.lo[1] + g.box.hi[1]) / 2;
      gl.glTranslated(cx - bx * scale, (o.height - cy) - by * scale, 0);
      gl.glScaled(scale, scale, scale);

      gl.glEnable(GL_POLYGON_OFFSET_FILL);
      gl.glPolygonOffset(1.0f, 1.0f);
      gl.glEnableClientState(GL_COLOR_ARRAY);
      gl.glVertexPointer(3, GL_FLOAT, 0, g.triangle_xyz.data());
      gl.glColorPointer(4, GL_UNSIGNED_BYTE, 0, g.triangle_rgba.data());
      gl.glDrawArrays(GL_TRIANGLES, 0, GLsizei(g.triangle_xyz.size() / 3));
      gl.glDisableClientState(GL_COLOR_ARRAY);
      gl.glDisable(GL_POLYGON_OFFSET_FILL);

      double edge_px = g.typical_edge * scale;
      double alpha = std::clamp((edge_px - kEdgesInvisible) / (kEdgesOpaque - kEdgesInvisible), 0.0, 1.0);
      if (o.edges && alpha > 0.02 && panels[i].mesh) {
        std::vector<float> lines = build_edges(*panels[i].mesh, g);
        gl.glEnable(GL_BLEND);
        gl.glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        gl.glDepthMask(GL_FALSE);
        gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_FALSE);  // faded edges keep the faces' alpha
        gl.glLineWidth(float(ss));
        gl.glColor4ub(o.edge_color.r, o.edge_color.g, o.edge_color.b, GLubyte(std::lround(alpha * o.edge_color.a)));
        gl.glVertexPointer(3, GL_FLOAT, 0, lines.data());
        gl.glDrawArrays(GL_LINES, 0, GLsizei(lines.size() / 3));
        gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
        gl.glDepthMask(GL_TRUE);
        gl.glDisable(GL_BLEND);
      }
    }
    gl.glDisableClientState(GL_VERTEX_ARRAY);
    big = ctx.read_pixels();
  }
  Image img = downsample(big, ss);

  // Captions centred under their panels, on one line below the tallest panel. Each may
  // use the width up to halfway to its neighbours' centres (shifting within it) and is
  // cut short with ".." beyond that, so captions of narrow panels never run together.
  Rgba ink = ink_on(o.background);
  int caption_y = int(std::lround(line_y + total_h * scale / 2 + 6));
  caption_y = std::min(caption_y, o.height - text_height(text_scale) - 2);
  for (size_t i = 0; i < panels.size(); ++i) {
    if (panels[i].caption.empty()) continue;
    double centre = origin_x + slot_centre[i] * scale;
    double lo = i ? (centre + origin_x + slot_centre[i - 1] * scale) / 2 : 0.0;
    double hi = i + 1 < panels.size() ? (centre + origin_x + slot_centre[i + 1] * scale) / 2 : double(o.width);
    lo += lo > 0 ? text_scale * 3 : 2;  // a space between neighbouring captions
    hi -= hi < o.width ? text_scale * 3 : 2;
    double room = std::max(0.0, hi - lo);
    std::string text = panels[i].caption;
    if (text_width(text, text_scale) > room) {
      size_t fit = size_t(room / (kGlyphAdvance * text_scale));
      text = fit > 2 ? text.substr(0, fit - 2) + ".." : text.substr(0, fit);
    }
    int w = text_width(text, text_scale);
    double x = std::clamp(centre - w / 2.0, lo, std::max(lo, hi - w));
    draw_text(img, int(std::lround(x)), caption_y, text, ink, text_scale);
  }
  draw_legend(img, legend, legend_x, legend_y, o, text_scale);
  return img;
}

}  // namespace mvcs::core::render
