#include "vcs/pictures/SummaryImages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/depgraph/StepMesh.h"
#include "core/render/Image.h"
#include "core/render/Palette.h"
#include "core/render/Renderer.h"
#include "vcs/base/AtomicFile.h"

namespace mvcs::commands {

namespace fs = std::filesystem;
namespace rd = core::render;

std::vector<fs::path> write_summary_images(const vcs::PathSummary& s, const std::vector<std::vector<uint32_t>>& steps,
                                           const fs::path& dir, vcs::Progress* progress) {
  fs::create_directories(dir);
  std::vector<fs::path> written;
  std::vector<rd::Image> sheet;
  rd::RenderOptions ro;
  ro.width = 800;
  ro.height = 600;
  core::depgraph::StepMeshes meshes(s.deltas, s.faces);
  vcs::ProgressScope bar(progress, "Drawing steps", steps.size() + 1);
  for (size_t k = 0; k < steps.size(); ++k) {
    bar.advance(k);
    const core::depgraph::StepMesh step = meshes.next(steps[k]);
    const core::Mesh& m = step.mesh;
    std::vector<rd::Rgba> face_colors;
    for (uint8_t added : step.face_added) face_colors.push_back(added ? rd::kUseVertexColors : rd::kNeutralGray);
    // Added faces shade from green to gold by the strength of the change.
    std::vector<rd::Rgba> vertex_colors(m.vertex_count(), rd::kAddedGreen);
    if (!step.strength.empty()) {
      double top = 0;
      for (size_t v = 0; v < m.vertex_count(); ++v)
        if (step.vertex_added[v]) top = std::max(top, step.strength[v]);
      for (size_t v = 0; v < m.vertex_count(); ++v)
        vertex_colors[v] = step.vertex_added[v]
                               ? rd::blend(rd::kAddedGreen, rd::kStrongChangeGold, top > 0 ? step.strength[v] / top : 0)
                               : rd::kNeutralGray;
    }
    rd::Panel panel{&m, face_colors, vertex_colors, ""};
    char caption[160];
    std::snprintf(caption, sizeof caption, "step %zu/%zu: %zu commits, +%zu -%zu faces", k + 1, steps.size(),
                  steps[k].size(), step.stats.faces_added, step.stats.faces_deleted);
    panel.caption = caption;
    std::vector<rd::LegendEntry> legend{{rd::kAddedGreen, "added"}, {rd::kStrongChangeGold, "strong change"}};
    rd::Image img = rd::render({panel}, legend, ro);
    char name[32];
    std::snprintf(name, sizeof name, "step_%02zu.png", k + 1);
    vcs::write_file_atomic(dir / name, rd::encode_png(img));
    written.push_back(dir / name);
    sheet.push_back(std::move(img));
  }
  bar.advance(steps.size());
  if (!sheet.empty()) {
    int columns = int(std::ceil(std::sqrt(double(sheet.size()))));
    vcs::write_file_atomic(dir / "summary.png", rd::encode_png(rd::contact_sheet(sheet, columns, 400, 300)));
    written.push_back(dir / "summary.png");
  }
  return written;
}

}  // namespace mvcs::commands
