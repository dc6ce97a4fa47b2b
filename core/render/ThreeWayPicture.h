// The picture of a three-way mesh diff and merge (thesis ch. 4.6, Figures 4.1 bottom and
// 4.8): base, ours, theirs and the merged mesh side by side under one camera. The colours
// follow the two-way picture (core/render/DiffPicture.h), with brightness telling the
// side: ours' edits in light tints, theirs' in dark tints (core/render/Palette.h).
//  - base: faces ours deleted (or replaced) light red, theirs' dark red; vertices moved
//    light / dark blue.
//  - ours: faces ours added light green; vertices it moved light blue. theirs: the same
//    in dark green and dark blue.
//  - merged: added faces green of the side they came from; moved vertices blue of the
//    side whose move was applied.
//  - conflicts: the faces of every conflict's region yellow, on all four panels.
//  - everything else neutral gray; flat shaded with edges, as render() draws.
// Blue saturation grows with the move, one scale for both sides (the largest move is
// full tint), and starts at kThreeWayMoveFloor so that a small move on a big mesh still
// shows. A region both sides edited identically is shown as ours' on base and merged.
// The legend counts each side's edits and the conflicts, listing only the kinds present
// ("no edits on either side" when there are none); captions are "base", "ours",
// "theirs" and "merged (N conflicts)" or "merged (clean)". Small changed spots on a big
// mesh get close-up rows below the main one (core/render/CloseUps.h).
#pragma once

#include "core/Mesh.h"
#include "core/merge/MeshMerge.h"
#include "core/render/Renderer.h"

namespace mvcs::core::render {

// The least tint of a moved vertex (0 gray .. 1 full blue).
inline constexpr double kThreeWayMoveFloor = 0.45;

// Renders `result` (merge_meshes(base, ours, theirs), whose labels it reads). Throws
// RenderError when the labels do not match the meshes' sizes, or as render() does.
Image render_three_way(const Mesh& base, const Mesh& ours, const Mesh& theirs, const merge::MergeResult& result,
                       const RenderOptions& options);

}  // namespace mvcs::core::render
