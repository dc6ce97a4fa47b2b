// `mvcs blame --image`: the blamed mesh with each face coloured by its commit's age.
//
// Colours run along a perceptual ramp from dark purple (the oldest commit owning faces)
// through blue and green to yellow (the newest), evenly by position in the path's
// history (core/render/Palette.h's age_color); faces are nearly flat (Panel::shaded
// false), so a face's colour is its commit's. The title names the path, revision and
// view. The legend has one entry per commit ("short-id date subject (N faces)"), or,
// with more commits than `max_legend`, that many bins of consecutive commits, each
// drawn in its middle's colour ("date..date first..last (K commits, N faces)"), and
// faces take their bin's colour so the legend reads true.
#pragma once

#include <string>

#include "core/render/Image.h"
#include "core/render/Renderer.h"
#include "vcs/history/Blame.h"

namespace mvcs::vcs {

struct BlameImageOptions {
  core::render::RenderOptions render;  // size, view, edges
  size_t max_legend = 10;
  // The path the caption names, as the user typed it (default: the blame's repo path).
  std::string label;
};

// Per face colours and the legend, without rendering (for tests and other renderers).
struct BlameColors {
  std::vector<core::render::Rgba> face_colors;
  std::vector<core::render::LegendEntry> legend;
};
BlameColors blame_colors(const Blame& blame, size_t max_legend);

// Throws core::render::RenderError when no OSMesa context can be made.
core::render::Image render_blame(const Blame& blame, const BlameImageOptions& options);

}  // namespace mvcs::vcs
