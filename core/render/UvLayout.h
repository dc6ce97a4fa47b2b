// The texture-space view of a diff's uv changes: the uv layout of the faces whose
// attributes changed with their corners in place, before (left) and after (right), in
// one frame, as an artist's uv editor shows it. The changed faces are outlined and ringed
// in the attributes colour (core/render/Palette.h), every other face with texcoords in light
// gray for context, the unit square in the rule gray; each half is captioned ("uv
// before: NAME", "uv after: NAME") in a band of its own. Drawn on the CPU (no OSMesa).
//
// Faces without texcoords on a corner are left out. Empty when no changed face has
// texcoords on both sides (has_uv_view says so beforehand).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "core/Mesh.h"
#include "core/render/Renderer.h"

namespace mvcs::core::render {

// Whether some face pair (a's face, b's face) has texcoords on every corner on both sides.
bool has_uv_view(const Mesh& a, const Mesh& b, const std::vector<std::pair<uint32_t, uint32_t>>& changed);

// A width x height image; text at `text_scale` (BitmapFont.h); text boxes appended to
// `boxes` (when set) moved down by `y_offset`, where the caller pastes the image.
Image render_uv_layout(const Mesh& a, const Mesh& b, const std::vector<std::pair<uint32_t, uint32_t>>& changed,
                       const std::string& caption_a, const std::string& caption_b, int width, int height,
                       int text_scale, std::vector<TextBox>* boxes, int y_offset);

}  // namespace mvcs::core::render
