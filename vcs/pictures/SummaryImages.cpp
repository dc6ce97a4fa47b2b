#include "vcs/pictures/SummaryImages.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/depgraph/StepMesh.h"
#include "core/geometry/MeshBuilder.h"
#include "core/render/Image.h"
#include "core/render/Palette.h"
#include "core/render/Renderer.h"
#include "vcs/base/AtomicFile.h"
#include "vcs/pictures/PictureTitle.h"

namespace mvcs::commands {

namespace fs = std::filesystem;
namespace rd = core::render;

namespace {

// The faces a step deleted, as they were (positions only).
core::Mesh deleted_faces(const vcs::PathSummary& s, const std::vector<uint32_t>& deleted) {
  const core::Mesh nothing;
  core::geometry::MeshBuilder ghost(nothing);
  std::vector<uint32_t> corners;
  for (uint32_t f : deleted) {
    corners.clear();
    for (const auto& p : s.faces.corners(s.deltas, f)) corners.push_back(ghost.add_vertex(p));
    ghost.add_face(corners);
  }
  return ghost.finish();
}

std::string commits_of(const vcs::PathSummary& s, const std::vector<uint32_t>& step) {
  if (step.empty()) return "";
  auto [lo, hi] = std::minmax_element(step.begin(), step.end());
  std::string ids = s.commits[*lo].short_hex(7);
  if (*hi != *lo) ids += ".." + s.commits[*hi].short_hex(7);
  return ids;
}

}  // namespace

std::vector<fs::path> write_summary_images(const vcs::PathSummary& s, const std::vector<std::vector<uint32_t>>& steps,
                                           const fs::path& dir, vcs::Progress* progress) {
  fs::create_directories(dir);
  vcs::ProgressScope bar(progress, "Drawing steps", 2 * steps.size() + 1);
  // Every step first, so that all panels share one camera and scale: the box of every
  // mesh and ghost of the level.
  core::depgraph::StepMeshes meshes(s.deltas, s.faces);
  std::vector<core::depgraph::StepMesh> after;
  std::vector<core::Mesh> ghosts;
  core::geometry::Box frame;
  for (size_t k = 0; k < steps.size(); ++k) {
    bar.advance(k);
    after.push_back(meshes.next(steps[k]));
    ghosts.push_back(deleted_faces(s, after.back().stats.deleted));
    for (const core::Mesh* m : {&after.back().mesh, &ghosts.back()})
      for (uint32_t v = 0; v < m->vertex_count(); ++v) frame.add(core::geometry::position(*m, v));
  }
  std::vector<fs::path> written;
  std::vector<rd::Image> sheet;
  rd::RenderOptions ro;
  ro.width = 800;
  ro.height = 600;
  for (size_t k = 0; k < steps.size(); ++k) {
    bar.advance(steps.size() + k);
    const core::depgraph::StepMesh& step = after[k];
    const core::Mesh& m = step.mesh;
    std::vector<rd::Rgba> face_colors;
    for (uint8_t added : step.face_added) face_colors.push_back(added ? rd::kUseVertexColors : rd::kNeutralGray);
    // Added faces deepen in the added colour with the strength of the change (ch. 3.5).
    double top = 0;
    for (size_t v = 0; v < m.vertex_count() && !step.strength.empty(); ++v)
      if (step.vertex_added[v]) top = std::max(top, step.strength[v]);
    std::vector<rd::Rgba> vertex_colors(m.vertex_count(), rd::kNeutralGray);
    for (size_t v = 0; v < m.vertex_count(); ++v)
      if (step.vertex_added[v])
        vertex_colors[v] = top > 0 ? rd::move_color(rd::kAdded, step.strength[v] / top) : rd::kAdded;
    rd::Panel panel;
    panel.mesh = &m;
    panel.face_colors = std::move(face_colors);
    panel.vertex_colors = std::move(vertex_colors);
    panel.ghost = &ghosts[k];
    panel.frame = frame;
    panel.caption = "step " + std::to_string(k + 1) + "/" + std::to_string(steps.size()) + ": " +
                    rd::counted(steps[k].size(), "commit", "commits") + ", +" + std::to_string(step.stats.faces_added) +
                    " -" + std::to_string(step.stats.faces_deleted) + " faces";
    std::vector<rd::LegendEntry> legend;
    if (step.stats.faces_added)
      legend.push_back({rd::kAdded, top > 0 ? "added faces: deeper where farther from what was deleted" : "added faces"});
    if (ghosts[k].face_count()) legend.push_back({rd::kDeleted, "deleted faces, drawn as a wire"});
    const uint32_t last = steps[k].empty() ? 0 : *std::max_element(steps[k].begin(), steps[k].end());
    ro.title = {vcs::printable_line(s.path, 80) + ", step " + std::to_string(k + 1) + " of " + std::to_string(steps.size()) + ": " +
                    commits_of(s, steps[k]) + ", " + rd::view_name(ro.view),
                steps[k].empty() ? "" : "last: " + vcs::printable_line(s.subjects[last], 80)};
    rd::Image img = rd::render({panel}, legend, ro);
    char name[32];
    std::snprintf(name, sizeof name, "step_%02zu.png", k + 1);
    vcs::write_file_atomic(dir / name, rd::encode_png(img));
    written.push_back(dir / name);
    sheet.push_back(std::move(img));
  }
  bar.advance(2 * steps.size());
  if (!sheet.empty()) {
    int columns = int(std::ceil(std::sqrt(double(sheet.size()))));
    vcs::write_file_atomic(dir / "summary.png", rd::encode_png(rd::contact_sheet(sheet, columns, 400, 300)));
    written.push_back(dir / "summary.png");
  }
  return written;
}

}  // namespace mvcs::commands
