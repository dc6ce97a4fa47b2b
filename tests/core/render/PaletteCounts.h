// Pictures read back by the palette's colours (core/render/Palette.h), for tests that
// check what a picture shows: how many pixels of each kind of change, outside the
// legend and the labels.
//
// A pixel is of colour C when it is a shade of neutral gray moved 30% to 100% of the
// way towards C (pixel = a * gray + b * (C - gray), t = b / a in [0.3, 1], up to a small
// residual): lighting scales a face's colour, a move's gradient blends it with gray and
// faded edges add dark gray, and none of these leave that plane or pass C. A picture is
// read against the colours it can have (two-way or three-way): shaded, blue and sky
// blue lie in nearly one plane through gray and differ only by how far along it. Pixels
// within 45 levels of gray count as gray or other: no hue is sure there.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "core/render/Palette.h"
#include "core/render/Renderer.h"

namespace mvcs::test {

using core::render::Image;
using core::render::kNeutralGray;
using core::render::Rgba;
using core::render::TextBox;

enum class Hue { Gray, Deleted, Added, Moved, Attributes, Conflict, Ours, Theirs, Other };

inline const std::vector<std::pair<Hue, Rgba>>& palette_hues() {
  using namespace core::render;
  static const std::vector<std::pair<Hue, Rgba>> hues{{Hue::Deleted, kDeleted},     {Hue::Added, kAdded},
                                                      {Hue::Moved, kMoved},         {Hue::Attributes, kAttributes},
                                                      {Hue::Conflict, kConflict},   {Hue::Ours, kOurs},
                                                      {Hue::Theirs, kTheirs}};
  return hues;
}

inline const std::vector<Hue> kTwoWayHues{Hue::Deleted, Hue::Added, Hue::Moved, Hue::Attributes};
inline const std::vector<Hue> kThreeWayHues{Hue::Conflict, Hue::Ours, Hue::Theirs};

// How far along from gray towards `hue` the pixel is (0 gray .. 1 the full colour, as
// the plane fit of hue_of finds it), or 0 when the pixel is not of that hue at all.
inline double share_of(Rgba c, Hue hue);

struct HueFit {
  Hue hue = Hue::Other;
  double share = 0, residual = 1;
};

// The candidate whose plane through gray the pixel lies closest to, with t in [0.3, 1].
inline HueFit fit_hue(Rgba c, const std::vector<Hue>& candidates) {
  const std::array<double, 3> p{double(c.r), double(c.g), double(c.b)};
  const double size = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
  HueFit best;
  best.residual = 0.035;
  // Ink, and near gray (an edge drawn over a face, a pale blend): no hue is sure there.
  if (size < 60 || std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) < 45) return best;
  const std::array<double, 3> g{kNeutralGray.r / 255.0, kNeutralGray.g / 255.0, kNeutralGray.b / 255.0};
  for (const auto& [hue, color] : palette_hues()) {
    if (std::find(candidates.begin(), candidates.end(), hue) == candidates.end()) continue;
    const std::array<double, 3> d{color.r / 255.0 - g[0], color.g / 255.0 - g[1], color.b / 255.0 - g[2]};
    // Least squares p = a g + b d.
    double gg = 0, gd = 0, dd = 0, pg = 0, pd = 0;
    for (int k = 0; k < 3; ++k) gg += g[k] * g[k], gd += g[k] * d[k], dd += d[k] * d[k], pg += p[k] * g[k], pd += p[k] * d[k];
    const double det = gg * dd - gd * gd;
    const double a = (pg * dd - pd * gd) / det, b = (pd * gg - pg * gd) / det;
    if (!(a > 0) || b / a < 0.3 || b / a > 1.08) continue;
    double r2 = 0;
    for (int k = 0; k < 3; ++k) r2 += (p[k] - a * g[k] - b * d[k]) * (p[k] - a * g[k] - b * d[k]);
    const double residual = std::sqrt(r2) / size;
    if (residual < best.residual) best = {hue, std::min(1.0, b / a), residual};
  }
  return best;
}

inline Hue hue_of(Rgba c, const std::vector<Hue>& candidates) {
  HueFit f = fit_hue(c, candidates);
  if (f.hue != Hue::Other) return f.hue;
  return std::abs(c.r - c.g) < 6 && std::abs(c.g - c.b) < 6 && c.r >= 60 ? Hue::Gray : Hue::Other;
}

inline double share_of(Rgba c, Hue hue) {
  HueFit f = fit_hue(c, {hue});
  return f.hue == hue ? f.share : 0.0;
}

// Pixels of each hue in rows [y0, y1), leaving out each text box and the legend swatch
// left of it.
inline std::map<Hue, size_t> count_hues(const Image& img, const std::vector<TextBox>& texts,
                                        const std::vector<Hue>& candidates, int y0 = 0, int y1 = -1) {
  if (y1 < 0) y1 = img.height;
  std::vector<uint8_t> skip(size_t(img.width) * size_t(img.height), 0);
  for (const TextBox& t : texts)
    for (int y = std::max(0, t.y0 - 8); y < std::min(img.height, t.y1 + 8); ++y)
      for (int x = std::max(0, t.x0 - 28); x < std::min(img.width, t.x1 + 4); ++x) skip[size_t(y) * size_t(img.width) + size_t(x)] = 1;
  std::map<Hue, size_t> n;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = 0; x < img.width; ++x)
      if (!skip[size_t(y) * size_t(img.width) + size_t(x)]) ++n[hue_of(img.at(x, y), candidates)];
  return n;
}

// The texts drawn that contain `word`.
inline size_t texts_with(const std::vector<TextBox>& texts, const std::string& word) {
  size_t n = 0;
  for (const TextBox& t : texts) n += t.text.find(word) != std::string::npos;
  return n;
}

}  // namespace mvcs::test
