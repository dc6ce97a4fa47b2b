// The picture of a two-way mesh diff (thesis ch. 4.5.2, Figure 4.1 top): the original
// and the derivative side by side under one camera, deleted faces in the deleted colour
// on the original, added faces in the added colour on the derivative, moved vertices
// blue, deeper the farther they moved (move_color, interpolated across faces), faces
// whose attributes (uv, normals, colours, material, ...; core/matching/ElementChange.h)
// changed while their corners stayed put purple, everything else neutral gray; flat
// shaded with edges. The colours are core/render/Palette.h's. Merged and split vertices
// (one gone, or new, where the other mesh has a vertex) are marked with crosses on both
// sides. The legend lists only the kinds present, in words ("no changes" when there are
// none); options.title names what is compared. When faces changed only in their
// attributes and have texcoords, the bottom kUvRow of a picture at least 480x480 is
// their uv layout before and after (core/render/UvLayout.h).
// Small or hidden changed spots (a sculpt stroke on a dense mesh) get close-up rows below
// (core/render/CloseUps.h).
#pragma once

#include <string>

#include "core/Mesh.h"
#include "core/matching/MeshDiff.h"
#include "core/render/Renderer.h"

namespace mvcs::core::render {

inline constexpr double kUvRow = 0.32;  // of the height

// Renders `d` (the diff of a to b). Captions name the sides. When d has an alignment, a
// is drawn carried into b's frame (core/matching/Alignment.h), and `alignment` (printable
// ASCII, how the transform reads) is the legend's last line. Throws RenderError.
Image render_two_way(const Mesh& a, const Mesh& b, const matching::MeshDiff& d, const RenderOptions& options,
                     const std::string& caption_a = "original", const std::string& caption_b = "derivative",
                     const std::string& alignment = "");

}  // namespace mvcs::core::render
