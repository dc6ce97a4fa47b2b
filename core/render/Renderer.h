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
// would otherwise turn the colour of its wireframe). Titles, captions and legend labels
// use a built-in 5x8 bitmap font, doubled unless the image is under 320 pixels.
//
// Layout: the title lines top left, the legend under them (as a column beside the panels
// or flowed across the width above them, whichever leaves the panels the larger scale),
// the captions under the panels (wrapped onto two lines when they are wide); each in a
// band of its own, so no text overlaps a mesh, and every text is cut short with ".."
// rather than run past the canvas (at any size from 320x240 up).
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
#include <utility>
#include <vector>

#include "core/Mesh.h"
#include "core/geometry/Box.h"
#include "core/geometry/Vec3.h"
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
std::string view_name(View view);                       // "iso view", as titles say it

// What a close-up of a face would show (Panel::close_up_focus), in the order close-ups
// are given (core/render/CloseUps.h): conflicts first, then the largest edits of each
// side in turn, minor changes (attributes only) last; none never gets one.
inline constexpr std::uint8_t kFocusNone = 0, kFocusConflict = 1, kFocusFirstSide = 2, kFocusSecondSide = 3,
                              kFocusMinor = 4;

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
  // false: every face nearly in its colour as given, lit only from 85% to 100% so that
  // the form still reads (blame: the colour is the commit's).
  bool shaded = true;
  // Optional: faces drawn as a wire in ghost_color on top of the panel, in the mesh's
  // coordinates (a summary step's deleted faces). Not owned; must outlive render().
  const Mesh* ghost = nullptr;
  Rgba ghost_color = kDeleted;
  // Optional: vertices marked with a black cross on a white rim, on top (a diff's merged
  // or split vertices). Indices into the mesh's vertices; out-of-range ones are ignored.
  std::vector<uint32_t> marked_vertices;
  // Optional: hedgehog lines, likewise drawn on top: from a vertex along a direction in
  // the mesh's coordinates (a diff's changed normals; any length, drawn as long as a
  // cross's arm). Out-of-range vertices and zero or non-finite directions are ignored.
  std::vector<std::pair<uint32_t, geometry::Vec3>> hedgehogs;
  // Optional: the box, in mesh coordinates, that the camera frames in place of the
  // panel's own bounds, so that panels rendered one by one share one camera and scale
  // (a summary sheet's steps). Empty: the drawn faces' bounds.
  geometry::Box frame;
  // Optional, empty or mesh->vertex_count() entries (0: none; infinite: the largest): a
  // per-vertex size, such as a move's length, that close-ups (CloseUps.h) draw relative
  // to the region they show. A close-up redraws each vertex with a size in
  // move_color(amount_color, size / the largest size among its vertices), so a small
  // change is as vivid in its close-up as the largest change is in the whole picture.
  std::vector<double> vertex_amounts;
  Rgba amount_color{};
  // Optional, empty or mesh->face_count() entries: what a close-up of the face would be
  // for (kFocus* above). Empty: every face with a colour of its own is a kFocusFirstSide
  // edit.
  std::vector<std::uint8_t> close_up_focus;
  // Optional, empty or mesh->face_count() entries: the faces whose region's boundary is
  // drawn as a thick line in outline_color (with a dark rim) over their own colours (a
  // conflict that covers most of the mesh).
  std::vector<std::uint8_t> outline_faces;
  Rgba outline_color = kConflict;
};

// Where a text was drawn, in final-image pixels: [x0, x1) x [y0, y1).
struct TextBox {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  std::string text;
};

struct LegendEntry {
  Rgba color;  // the swatch; alpha 0: none (a legend of words only has no swatch column)
  std::string label;  // printable ASCII; drawn with a built-in bitmap font
};

// A number as legends print it: three significant digits ("0.606", "7.8", "1.2e+03").
std::string legend_number(double x);
// A count as legends say it: "1 face", "3 faces" (`one` and `many` are the nouns).
std::string counted(size_t n, const char* one, const char* many);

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
  // Font pixels per glyph pixel (BitmapFont.h); 0: 2, or 1 under 320 pixels. A picture
  // made of several renders sets it once for all of them.
  int text_scale = 0;
  // Lines drawn top left above the legend and the panels: what the picture shows (path,
  // revisions, view). Printable ASCII; a line too wide wraps once at a space.
  std::vector<std::string> title;
  // When set, receives the box of every text drawn (tests check they fit the canvas).
  // Not owned; written during the call only.
  std::vector<TextBox>* text_boxes = nullptr;
};

// A face colour meaning "take the vertex colours" (alpha 0); colours are Palette.h's.
inline constexpr Rgba kUseVertexColors{0, 0, 0, 0};

// Renders the panels left to right, their bounding boxes centred on one line, with the
// title and the boxed legend in the top-left corner. Panels with empty meshes keep
// their slot.
Image render(const std::vector<Panel>& panels, const std::vector<LegendEntry>& legend,
             const RenderOptions& options);

}  // namespace mvcs::core::render
