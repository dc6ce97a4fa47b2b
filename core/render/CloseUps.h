// A row of panels with close-ups of its small or hidden changed spots below it, as the
// thesis's figures inset the small edits (Figure 4.1): on a big mesh a change of a few
// faces is a few pixels at the scale that frames the whole mesh, and a change on the far
// side is not seen at all.
//
// A face counts as changed when its close_up_focus is not kFocusNone or, without one,
// when its face colour is set and is not neutral gray, or when it takes vertex colours
// and one of its corners is not neutral gray. The changed faces
// of all panels (the panels share one coordinate frame, as a diff's or merge's meshes do)
// are clustered in space. A cluster gets a close-up when its box is under kCloseUpSpot of
// the panels' box diagonal, or when most of its faces are behind other faces from the
// camera (a coarse depth map per panel) and its box is under kHiddenSpotMax of it. Up to kMaxCloseUps of them each get a row below
// the main one, chosen by the panels' close_up_focus (Renderer.h): spots with a conflict
// first, then the largest spot of each side in turn, then minor ones (attributes only),
// faces marked kFocusNone never, and no spot that a close-up already chosen shows; every panel cut to a ball around the
// spot (faces whose centroid lies inside), framed by its own camera, with the panels'
// vertex_amounts (a diff's moves) drawn relative to the largest among the vertices it
// shows (Renderer.h). When the spot faces
// away from the viewer (its summed normal, pointing to the side of its plane with less of
// the surrounding surface, whatever the faces' orientation), all panels of the row are
// turned by one rotation about the spot's centre so that it faces the viewer; a hidden
// spot with no one facing is seen from behind. Rows are labelled "close-up N" (", turned
// to face you" when turned) in a box of their own, beside or above the row's panels; the main row keeps the legend and the larger share
// of the height. Images under 320x300 pixels get no close-ups.
//
// Errors as render(): RenderError. The panels' meshes are only read.
#pragma once

#include <vector>

#include "core/render/Renderer.h"

namespace mvcs::core::render {

inline constexpr double kCloseUpSpot = 0.15;    // of the box diagonal
inline constexpr double kHiddenSpotMax = 0.5;   // of the box diagonal
inline constexpr int kMaxCloseUps = 2;

Image render_with_close_ups(const std::vector<Panel>& panels, const std::vector<LegendEntry>& legend,
                            const RenderOptions& options);

}  // namespace mvcs::core::render
