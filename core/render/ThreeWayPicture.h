// The picture of a three-way mesh diff and merge (thesis ch. 4.6, Figures 4.1 bottom and
// 4.8): base, ours, theirs and the merged mesh side by side under one camera. Each side
// has its own colour (core/render/Palette.h: ours orange, theirs sky blue):
//  - base: the faces a side deleted or replaced, in that side's colour.
//  - ours, theirs: the faces that side added, in its colour; the vertices it moved shaded
//    towards its colour (move_color: deeper the farther, one scale for both sides, with
//    a floor so that a small move on a big mesh still shows).
//  - merged: added faces and applied moves in the colour of the side they came from.
//  - conflicts: the faces of every conflict's region yellow, on all four panels; when
//    they are more than kConflictOutline of base's faces, the regions' boundaries drawn
//    as a yellow outline instead, so that each side's colours show inside.
//  - close-ups (core/render/CloseUps.h) go to conflicts first, then to each side's
//    largest edits in turn; faces no side edited never get one.
//  - everything else neutral gray; flat shaded with edges, as render() draws.
// A region both sides edited identically is shown as ours' on base and merged. The
// legend has one line per side that edited ("ours: 12 faces made, 8 replaced, 30
// vertices moved"; "no edits on either side" when there are none) and one for the
// conflicts; captions are "base: what each side changed", "ours", "theirs" and
// "merged (N conflicts)" or "merged (clean)". options.title names the path and
// revisions. Small changed spots on a big mesh get close-up rows below the main one
// (core/render/CloseUps.h).
#pragma once

#include "core/Mesh.h"
#include "core/merge/MeshMerge.h"
#include "core/render/Renderer.h"

namespace mvcs::core::render {

inline constexpr double kConflictOutline = 0.5;  // of base's faces

// Renders `result` (merge_meshes(base, ours, theirs), whose labels it reads). Throws
// RenderError when the labels do not match the meshes' sizes, or as render() does.
Image render_three_way(const Mesh& base, const Mesh& ours, const Mesh& theirs, const merge::MergeResult& result,
                       const RenderOptions& options);

}  // namespace mvcs::core::render
