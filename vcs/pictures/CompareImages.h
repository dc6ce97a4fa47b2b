// `mvcs compare`'s pictures (thesis ch. 5.6): the distance heat map (Fig. 5.7), the
// edit-distance coordinates (Fig. 5.6) and the finals coloured by label (Fig. 5.4).
// Colours come from core/render/Palette.h (distance_color, workflow_color, label_color).
#pragma once

#include <array>
#include <vector>

#include "core/render/Image.h"
#include "core/render/Renderer.h"
#include "vcs/ops/CompareWorkflows.h"

namespace mvcs::vcs {

// The matrix, one cell per snapshot pair (larger cells for few snapshots), coloured
// linearly from 0 (black) to the largest distance (dark red), with gaps between workflows,
// each workflow's colour along the top and left edges, the colour scale and the workflows'
// names on the right; `cursors` (rows) are drawn as white lines across (the thesis's time
// cursors).
core::render::Image heatmap_image(const WorkflowComparison& c, const std::vector<size_t>& cursors);

// The Isomap points (core/crosscomp/Isomap.h), one per row, seen along two directions
// (axes 1-2 and 1-3): each workflow's snapshots as dots in its colour joined in temporal
// order, its first snapshot ringed.
core::render::Image embed_image(const WorkflowComparison& c, const std::vector<std::array<double, 3>>& points);

// The final meshes side by side, the reference's faces in their labels' colours and every
// other final's faces in the colour of the reference face they correspond to, unmatched
// faces dark red. Reads the finals from the repository. Throws core::render::RenderError
// when no OSMesa context can be made.
core::render::Image finals_image(Repository& repo, const WorkflowComparison& c,
                                 const core::render::RenderOptions& options);

}  // namespace mvcs::vcs
