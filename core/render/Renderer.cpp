#include "core/render/Renderer.h"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <string>
#include <utility>

#include "core/render/BitmapFont.h"
#include "core/render/OsMesaContext.h"
#include "core/render/OsMesaLibrary.h"
#include "core/render/PanelGeometry.h"
#include "core/render/TextFit.h"
#include "core/render/ViewBasis.h"

namespace mvcs::core::render {

std::string legend_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

std::string counted(size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::optional<View> parse_view(std::string_view name) {
  if (name == "front") return View::front;
  if (name == "side") return View::side;
  if (name == "top") return View::top;
  if (name == "iso") return View::iso;
  return std::nullopt;
}

std::string view_name(View view) {
  switch (view) {
    case View::front: return "front view";
    case View::side: return "side view";
    case View::top: return "top view";
    case View::iso: break;
  }
  return "iso view";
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

// The legend's entries in `columns` columns (row by row), their labels cut to fit.
struct LegendBox {
  int width = 0, height = 0, columns = 1, column_width = 0;
  int swatch = kSwatch + kLegendPad;  // room for a swatch and its gap; 0 when none has one
  std::vector<std::string> labels;
};

// The legend within `room` pixels of width: one column, or as many as fit (`flow`).
LegendBox legend_box(const std::vector<LegendEntry>& legend, int text_scale, int room, bool flow) {
  LegendBox b;
  if (legend.empty()) return b;
  if (std::none_of(legend.begin(), legend.end(), [](const LegendEntry& e) { return e.color.a != 0; })) b.swatch = 0;
  const int chrome = kLegendPad + b.swatch + kLegendPad;  // box side, swatch and gap, box side
  int label = 0;
  for (const auto& e : legend) {
    b.labels.push_back(fit_text(e.label, std::max(0, room - chrome), text_scale));
    label = std::max(label, text_width(b.labels.back(), text_scale));
  }
  b.column_width = b.swatch + label + 2 * kLegendPad;
  if (flow) b.columns = std::clamp((room - kLegendPad) / b.column_width, 1, int(legend.size()));
  int rows = (int(legend.size()) + b.columns - 1) / b.columns;
  b.width = kLegendPad + b.columns * b.column_width - kLegendPad;
  b.height = kLegendPad + rows * kLegendRow - (kLegendRow - kSwatch) + kLegendPad;
  return b;
}

void draw_legend(Image& img, const std::vector<LegendEntry>& legend, const LegendBox& b, int x, int y,
                 const RenderOptions& o, int text_scale) {
  if (!b.width) return;
  Rgba bg = o.background;
  bg.a = 255;
  Rgba ink = ink_on(bg);
  fill_rect(img, x, y, x + b.width, y + b.height, bg);
  frame_rect(img, x, y, x + b.width, y + b.height, ink);
  for (size_t i = 0; i < legend.size(); ++i) {
    int ry = y + kLegendPad + int(i) / b.columns * kLegendRow;
    int sx = x + kLegendPad + int(i) % b.columns * b.column_width;
    Rgba sw = legend[i].color;
    if (sw.a != 0) {
      sw.a = 255;
      fill_rect(img, sx, ry, sx + kSwatch, ry + kSwatch, sw);
      frame_rect(img, sx, ry, sx + kSwatch, ry + kSwatch, ink);
    }
    int ty = ry + (kSwatch - text_height(text_scale)) / 2 + 1;
    put_text(img, sx + b.swatch, ty, b.labels[i], ink, text_scale, o.text_boxes);
  }
}

// Where everything goes, in bands from the top: the title, the legend (beside the
// panels or across above them), the panels, their captions.
struct Layout {
  int text_scale = 2, line_h = 0, pad = 0, legend_y = 0, caption_lines = 0;
  std::vector<std::string> title;
  LegendBox legend;
  Rect region{0, 0, 0, 0};
  double scale = 1;
  std::vector<std::pair<double, double>> caption_room;  // per panel: pixel x from, to
  double origin_x() const { return (region.x0 + region.x1) / 2 - total_w * scale / 2; }  // layout x = 0
  double line_y() const { return (region.y0 + region.y1) / 2; }                          // layout y = 0
  double total_w = 0;
};

Layout plan_layout(const std::vector<Panel>& panels, const std::vector<LegendEntry>& legend, const RenderOptions& o,
                   const std::vector<double>& slot_centre, double total_w, double total_h) {
  Layout l;
  l.total_w = total_w;
  // Font pixels per glyph pixel: 2 for readability, 1 on thumbnails.
  l.text_scale = o.text_scale > 0 ? std::min(o.text_scale, 4) : std::min(o.width, o.height) < 320 ? 1 : 2;
  l.line_h = text_height(l.text_scale) + 4;
  const double margin = std::max(8.0, 0.04 * std::min(o.width, o.height));
  l.pad = int(std::min(margin, 10.0));
  for (const auto& t : o.title)
    for (auto& line : wrap_text(t, o.width - 2 * l.pad, l.text_scale, 2)) l.title.push_back(std::move(line));
  l.legend_y = l.title.empty() ? l.pad : l.pad + int(l.title.size()) * l.line_h + 2;
  const double top = l.title.empty() ? margin : std::max(margin, l.legend_y + margin / 2);
  const LegendBox column = legend_box(legend, l.text_scale, o.width - 2 * l.pad, false);
  const LegendBox across = legend_box(legend, l.text_scale, o.width - 2 * l.pad, true);
  auto scale_of = [&](const Rect& r) {
    if (r.w() <= 1 || r.h() <= 1) return 0.0;
    double sx = total_w > 0 ? r.w() / total_w : INFINITY, sy = total_h > 0 ? r.h() / total_h : INFINITY;
    double s = std::min(sx, sy);
    return std::isfinite(s) ? s : 1.0;
  };
  auto plan = [&](int caption_lines) {
    l.caption_lines = caption_lines;
    Rect full{margin, top, o.width - margin, o.height - margin - caption_lines * l.line_h - (caption_lines ? 6 : 0)};
    l.region = full, l.legend = column;
    if (column.width) {
      Rect beside = full, below = full;
      beside.x0 = std::max(full.x0, l.pad + column.width + margin / 2);
      below.y0 = std::max(full.y0, l.legend_y + across.height + margin / 2);
      if (scale_of(below) >= scale_of(beside)) l.region = below, l.legend = across;
      else l.region = beside;
      if (scale_of(l.region) <= 0) l.region = full, l.legend = column;  // a legend taller than the image: overlap it
    }
    l.scale = scale_of(l.region) > 0 ? scale_of(l.region) : 1;
    // Each caption may use the width up to halfway to its neighbours' centres.
    l.caption_room.clear();
    for (size_t i = 0; i < panels.size(); ++i) {
      double centre = l.origin_x() + slot_centre[i] * l.scale;
      double lo = i ? (centre + l.origin_x() + slot_centre[i - 1] * l.scale) / 2 + l.text_scale * 3 : 2.0;
      double hi = i + 1 < panels.size() ? (centre + l.origin_x() + slot_centre[i + 1] * l.scale) / 2 - l.text_scale * 3
                                        : o.width - 2.0;
      l.caption_room.push_back({lo, std::max(lo, hi)});
    }
  };
  // Captions wrap onto a second line when one is wider than its room; the second band
  // is taken from the panels only then.
  const bool captions = std::any_of(panels.begin(), panels.end(), [](const Panel& p) { return !p.caption.empty(); });
  plan(captions ? 1 : 0);
  for (size_t i = 0; captions && i < panels.size(); ++i)
    if (text_width(panels[i].caption, l.text_scale) > l.caption_room[i].second - l.caption_room[i].first) {
      plan(2);
      break;
    }
  return l;
}

// Captions centred under their panels below the tallest one (shifting within their
// room), the title and the legend.
void draw_labels(Image& img, const Layout& l, const std::vector<Panel>& panels, const std::vector<LegendEntry>& legend,
                 const RenderOptions& o, const std::vector<double>& slot_centre, double total_h) {
  Rgba ink = ink_on(o.background);
  int caption_y = int(std::lround(l.line_y() + total_h * l.scale / 2 + 6));
  caption_y = std::min(caption_y, o.height - l.caption_lines * l.line_h);
  for (size_t i = 0; i < panels.size(); ++i) {
    auto [lo, hi] = l.caption_room[i];
    double centre = l.origin_x() + slot_centre[i] * l.scale;
    std::vector<std::string> lines = wrap_text(panels[i].caption, int(hi - lo), l.text_scale, l.caption_lines);
    for (size_t k = 0; k < lines.size(); ++k) {
      int w = text_width(lines[k], l.text_scale);
      double x = std::clamp(centre - w / 2.0, lo, std::max(lo, hi - w));
      put_text(img, int(std::lround(x)), caption_y + int(k) * l.line_h, lines[k], ink, l.text_scale, o.text_boxes);
    }
  }
  for (size_t k = 0; k < l.title.size(); ++k)
    put_text(img, l.pad, l.pad + int(k) * l.line_h, l.title[k], ink, l.text_scale, o.text_boxes);
  draw_legend(img, legend, l.legend, l.pad, l.legend_y, o, l.text_scale);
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

  const Layout layout = plan_layout(panels, legend, o, slot_centre, total_w, total_h);
  const double scale = layout.scale, origin_x = layout.origin_x(), line_y = layout.line_y();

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
    // Lines in passes of a colour and a width in output pixels (a rim, then the colour
    // inside it); over everything when `on_top`.
    auto draw_lines = [&](const std::vector<float>& lines, std::initializer_list<std::pair<Rgba, int>> passes,
                          bool on_top) {
      if (lines.empty()) return;
      if (on_top) gl.glDisable(GL_DEPTH_TEST);
      gl.glVertexPointer(3, GL_FLOAT, 0, lines.data());
      for (const auto& [c, width] : passes) {
        gl.glLineWidth(float(ss * width));
        gl.glColor4ub(c.r, c.g, c.b, 255);
        gl.glDrawArrays(GL_LINES, 0, GLsizei(lines.size() / 3));
      }
      if (on_top) gl.glEnable(GL_DEPTH_TEST);
    };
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
      draw_lines(g.outline_lines, {{kEdgeInk, 5}, {panels[i].outline_color, 3}}, false);  // a dark rim, then the colour
      // On top: the ghost is what is no longer there, often where new surface now is.
      draw_lines(g.ghost_lines, {{panels[i].ghost_color, 2}}, true);
      draw_lines(g.marker_lines, {{kBackgroundWhite, 5}, {kMarkBlack, 2}}, true);  // a light rim, then the dark cross
    }
    gl.glDisableClientState(GL_VERTEX_ARRAY);
    big = ctx.read_pixels();
  }
  Image img = downsample(big, ss);

  draw_labels(img, layout, panels, legend, o, slot_centre, total_h);
  return img;
}

}  // namespace mvcs::core::render
