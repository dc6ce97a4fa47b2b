// Offscreen rendering of meshes to RGBA images on the CPU (OSMesa, llvmpipe).
//
// The one entry point, render(), draws a row of panels side by side under one camera
// that frames them all at the same scale, so a reviewer can compare sizes: the two sides
// of a diff, the three inputs and the result of a merge, or a single mesh. Faces are flat
// shaded (one normal per face, from its polygon's Newell normal, so quads and n-gons
// shade as one flat polygon) and their edges are drawn on top.
//
// What is drawn: faces of three or more corners, as fans; back faces lit like front
// faces (meshes have holes and mixed orientation). Faces with a corner that is NaN, Inf
// or beyond 1e30 are skipped and left out of the framing; polylines are ignored. Edges
// fade out where the typical polygon side is only a few pixels on screen (a dense mesh
// would otherwise turn the colour of its wireframe). Captions and legend labels use a
// built-in 5x8 bitmap font, doubled unless the image is under 320 pixels.
//
// Errors: render() throws RenderError when no OSMesa context can be made or a panel's
// colour arrays do not match its mesh, and RenderUnavailable when libOSMesa cannot be
// loaded (it is loaded on the first render, core/render/OsMesaLibrary.h). It never
// prints. It is safe to call from several threads; each call makes and destroys its own
// context.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "core/Mesh.h"
#include "core/render/Image.h"
#include "core/render/Palette.h"

namespace mvcs::core::render {

struct RenderError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// Nothing can be drawn on this machine: libOSMesa is missing or unusable. The message
// names the library and the package to install.
struct RenderUnavailable : RenderError {
  using RenderError::RenderError;
};

// Camera directions, all with +Y up except top (looking down -Y, with -Z up on screen).
// front looks along -Z, side along -X, iso from (+1,+1,+1) towards the centre.
enum class View { front, side, top, iso };
std::optional<View> parse_view(std::string_view name);  // "front", "side", "top", "iso"

// One mesh in the row. The colour of a face is face_colors[f] when that colour's alpha
// is non-zero; otherwise it is vertex_colors interpolated across the face (a moved-
// vertex gradient, a blame of vertices). With both arrays empty every face is neutral
// gray. Sizes: face_colors is empty or has mesh->face_count() entries; vertex_colors is
// empty or has mesh->vertex_count() entries.
struct Panel {
  const Mesh* mesh = nullptr;  // not owned; must outlive the render() call
  std::vector<Rgba> face_colors;
  std::vector<Rgba> vertex_colors;
  std::string caption;  // drawn centred under the panel; may be empty
  // Optional, empty or mesh->vertex_count() entries (0: none; infinite: the largest): a
  // per-vertex size, such as a move's length, that close-ups (CloseUps.h) draw relative
  // to the region they show. A close-up redraws each vertex with a size as neutral gray
  // blended toward amount_color by size / the largest size among its vertices, so a small
  // change is as vivid in its close-up as the largest change is in the whole picture.
  std::vector<double> vertex_amounts;
  Rgba amount_color{};
};

struct LegendEntry {
  Rgba color;
  std::string label;  // printable ASCII; drawn with a built-in bitmap font
};

// A number as legends print it: three significant digits ("0.606", "7.8", "1.2e+03").
std::string legend_number(double x);

struct RenderOptions {
  int width = 1024;  // pixels
  int height = 768;
  View view = View::iso;
  bool edges = true;
  Rgba background = kBackgroundWhite;
  Rgba edge_color = kEdgeInk;
  // Gap between neighbouring panels, as a fraction of the widest panel's width.
  double gap = 0.15;
  // Draws at this multiple of the size and box-filters down (1 = off; at most 4, and
  // less when the drawing buffer would pass 8192 pixels a side). Sizes are at most
  // 8192x8192; anything else throws RenderError.
  int supersample = 2;
};

// A face colour meaning "take the vertex colours" (alpha 0); colours are Palette.h's.
inline constexpr Rgba kUseVertexColors{0, 0, 0, 0};

// Renders the panels left to right, their bounding boxes centred on one line, with the
// legend boxed in the top-left corner. Panels with empty meshes keep their slot.
Image render(const std::vector<Panel>& panels, const std::vector<LegendEntry>& legend,
             const RenderOptions& options);

}  // namespace mvcs::core::render
