#include "core/render/UvLayout.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/geometry/Box.h"
#include "core/render/BitmapFont.h"
#include "core/render/Palette.h"
#include "core/render/TextFit.h"

namespace mvcs::core::render {
namespace {

bool face_has_uv(const Mesh& m, uint32_t f) {
  if (m.corner_texcoords.empty() || m.texcoord_dim < 2) return false;
  for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
    const uint32_t t = m.corner_texcoords[k];
    if (t == kNone || t >= m.texcoord_count()) return false;
  }
  return m.face_size(f) >= 2;
}

std::array<double, 2> uv(const Mesh& m, uint32_t corner) {
  const size_t t = m.corner_texcoords[corner];
  return {m.texcoords[t * m.texcoord_dim], m.texcoords[t * m.texcoord_dim + 1]};
}

// Where uv lands in a half: a square frame of `side` pixels at (x0, y0), v up.
struct Frame {
  double lo_u, lo_v, span;
  int x0, y0, side;
  std::pair<int, int> at(const std::array<double, 2>& p) const {
    return {x0 + int(std::lround((p[0] - lo_u) / span * side)), y0 + side - int(std::lround((p[1] - lo_v) / span * side))};
  }
};

// A face's sides, two pixels wide so that the outline reads.
void outline(Image& img, const Mesh& m, uint32_t f, const Frame& fr, Rgba c, bool bold) {
  const uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
  for (uint32_t k = b; k < e; ++k) {
    auto [x0, y0] = fr.at(uv(m, k));
    auto [x1, y1] = fr.at(uv(m, k + 1 == e ? b : k + 1));
    draw_line(img, x0, y0, x1, y1, c);
    if (bold) draw_line(img, x0 + 1, y0, x1 + 1, y1, c), draw_line(img, x0, y0 + 1, x1, y1 + 1, c);
  }
}

// A ring around face f's uv centroid when the face is smaller than the ring, so that a
// face a few pixels small is found; kept within the frame's square, clear of the captions.
void ring(Image& img, const Mesh& m, uint32_t f, const Frame& fr, Rgba c) {
  constexpr double kRadius = 9;
  const uint32_t b = m.face_offsets[f], e = m.face_offsets[f + 1];
  if (b == e) return;
  double x = 0, y = 0;
  int lo_x = INT32_MAX, hi_x = INT32_MIN, lo_y = INT32_MAX, hi_y = INT32_MIN;
  for (uint32_t k = b; k < e; ++k) {
    auto [px, py] = fr.at(uv(m, k));
    x += px, y += py;
    lo_x = std::min(lo_x, px), hi_x = std::max(hi_x, px), lo_y = std::min(lo_y, py), hi_y = std::max(hi_y, py);
  }
  if (std::max(hi_x - lo_x, hi_y - lo_y) >= 2 * kRadius) return;
  x /= double(e - b), y /= double(e - b);
  constexpr int kSteps = 128;
  for (double r : {kRadius, kRadius + 1})
    for (int i = 0; i < kSteps; ++i) {
      const double t = 6.283185307179586 * i / kSteps;
      const int px = int(std::lround(x + r * std::cos(t))), py = int(std::lround(y + r * std::sin(t)));
      if (px >= fr.x0 && px <= fr.x0 + fr.side && py >= fr.y0 && py <= fr.y0 + fr.side && px < img.width && py < img.height)
        img.set(px, py, c);
    }
}

}  // namespace

bool has_uv_view(const Mesh& a, const Mesh& b, const std::vector<std::pair<uint32_t, uint32_t>>& changed) {
  return std::any_of(changed.begin(), changed.end(), [&](const auto& p) { return face_has_uv(a, p.first) && face_has_uv(b, p.second); });
}

Image render_uv_layout(const Mesh& a, const Mesh& b, const std::vector<std::pair<uint32_t, uint32_t>>& changed,
                       const std::string& caption_a, const std::string& caption_b, int width, int height,
                       int text_scale, std::vector<TextBox>* boxes, int y_offset) {
  Image img;
  img.width = width, img.height = height;
  img.rgba.assign(size_t(width) * size_t(height) * 4, 255);
  std::vector<std::pair<uint32_t, uint32_t>> shown;
  for (const auto& p : changed)
    if (face_has_uv(a, p.first) && face_has_uv(b, p.second)) shown.push_back(p);
  if (shown.empty()) return img;
  for (int x = 0; x < width; ++x) img.set(x, 0, kRuleGray);

  // One frame for both halves: the changed faces' uvs on either side and the unit square.
  double lo[2] = {0, 0}, hi[2] = {1, 1};
  auto extend = [&](const Mesh& m, uint32_t f) {
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      auto p = uv(m, k);
      for (int i = 0; i < 2; ++i)
        if (std::isfinite(p[i])) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);
    }
  };
  for (const auto& [fa, fb] : shown) extend(a, fa), extend(b, fb);
  const double span = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  const int line_h = text_height(text_scale) + 4, pad = 8;
  const int side = std::max(8, std::min(width / 2 - 3 * pad, height - 2 * pad - 2 * line_h));
  const Rgba ink = kDarkInk, context{215, 215, 215, 255};
  const std::string label = "uv layout of the " + std::to_string(shown.size()) +
                            (shown.size() == 1 ? " face" : " faces") + " whose uv, normals or material changed";
  const std::string row = fit_text(label, width - 2 * pad, text_scale);
  put_text(img, pad, pad, row, ink, text_scale, boxes, y_offset);

  for (int half = 0; half < 2; ++half) {
    const Mesh& m = half ? b : a;
    Frame fr{lo[0], lo[1], span, half * width / 2 + (width / 2 - side) / 2, pad + line_h, side};
    // The unit square, then the mesh's other faces for context, then the changed ones.
    auto [ux0, uy0] = fr.at({0, 0});
    auto [ux1, uy1] = fr.at({1, 1});
    for (auto [x0, y0, x1, y1] : {std::array{ux0, uy0, ux1, uy0}, {ux1, uy0, ux1, uy1}, {ux1, uy1, ux0, uy1}, {ux0, uy1, ux0, uy0}})
      draw_line(img, x0, y0, x1, y1, kRuleGray);
    std::vector<uint8_t> is_changed(m.face_count(), 0);
    for (const auto& p : shown) is_changed[half ? p.second : p.first] = 1;
    auto inside = [&](uint32_t f) {  // context stays within the frame, clear of the labels
      for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
        auto p = uv(m, k);
        if (!(p[0] >= lo[0] && p[0] <= hi[0] && p[1] >= lo[1] && p[1] <= hi[1])) return false;
      }
      return true;
    };
    for (uint32_t f = 0; f < m.face_count(); ++f)
      if (!is_changed[f] && face_has_uv(m, f) && inside(f)) outline(img, m, f, fr, context, false);
    for (uint32_t f = 0; f < m.face_count(); ++f)
      if (is_changed[f]) outline(img, m, f, fr, kAttributes, true), ring(img, m, f, fr, kAttributes);
    const std::string caption =
        fit_text(std::string(half ? "uv after: " : "uv before: ") + (half ? caption_b : caption_a), width / 2 - 2 * pad, text_scale);
    const int cx = half * width / 2 + (width / 2 - text_width(caption, text_scale)) / 2;
    const int cy = std::min(height - line_h, fr.y0 + side + 4);
    put_text(img, cx, cy, caption, ink, text_scale, boxes, y_offset);
  }
  return img;
}

}  // namespace mvcs::core::render
