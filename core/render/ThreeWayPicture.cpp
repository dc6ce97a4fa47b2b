#include "core/render/ThreeWayPicture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/render/CloseUps.h"

namespace mvcs::core::render {
namespace {

using merge::VertexMove;

std::string faces(size_t n) { return std::to_string(n) + (n == 1 ? " face" : " faces"); }

struct Moves {
  double max = 0;                       // over both sides: the one blue scale
  double ours_max = 0, theirs_max = 0;  // finite moves only
  size_t ours = 0, theirs = 0;          // base vertices moved by each side
};

// Gray, or the blue of the side that moved the vertex (ours first).
Rgba vertex_color(const VertexMove& m, double max_move) {
  auto tint = [&](double d, Rgba blue) {
    double t = std::isfinite(d) && max_move > 0 ? d / max_move : 1.0;
    return blend(kNeutralGray, blue, kThreeWayMoveFloor + (1 - kThreeWayMoveFloor) * t);
  };
  if (m.ours != 0) return tint(m.ours, kOursMovedBlue);
  if (m.theirs != 0) return tint(m.theirs, kTheirsMovedBlue);
  return kNeutralGray;
}

Panel panel(const Mesh& mesh, const std::vector<uint8_t>& face_bits, const std::vector<VertexMove>& moves,
            double max_move, std::string caption, Rgba (*face_color)(uint8_t)) {
  if (face_bits.size() != mesh.face_count() || moves.size() != mesh.vertex_count())
    throw RenderError("three-way picture: the merge labels do not match the " + caption + " mesh (" +
                      std::to_string(face_bits.size()) + " face labels for " + std::to_string(mesh.face_count()) +
                      " faces, " + std::to_string(moves.size()) + " vertex labels for " +
                      std::to_string(mesh.vertex_count()) + " vertices)");
  Panel p{&mesh, std::vector<Rgba>(mesh.face_count()), std::vector<Rgba>(mesh.vertex_count()), std::move(caption)};
  for (size_t f = 0; f < face_bits.size(); ++f) p.face_colors[f] = face_color(face_bits[f]);
  for (size_t v = 0; v < moves.size(); ++v) p.vertex_colors[v] = vertex_color(moves[v], max_move);
  return p;
}

// Base: deletions red; the added-face colours are for the other panels.
Rgba base_face(uint8_t b) {
  if (b & merge::kFaceInConflict) return kConflictYellow;
  if (b & merge::kFaceEditedByOurs) return kOursDeletedRed;
  if (b & merge::kFaceEditedByTheirs) return kTheirsDeletedRed;
  return kUseVertexColors;
}
Rgba added_face(uint8_t b) {
  if (b & merge::kFaceInConflict) return kConflictYellow;
  if (b & merge::kFaceEditedByOurs) return kOursAddedGreen;
  if (b & merge::kFaceEditedByTheirs) return kTheirsAddedGreen;
  return kUseVertexColors;
}

}  // namespace

Image render_three_way(const Mesh& base, const Mesh& ours, const Mesh& theirs, const merge::MergeResult& result,
                       const RenderOptions& options) {
  const merge::MergeLabels& l = result.labels;
  Moves moves;
  for (const VertexMove& m : l.base_vertices) {
    if (std::isfinite(m.ours)) moves.ours_max = std::max(moves.ours_max, m.ours);
    if (std::isfinite(m.theirs)) moves.theirs_max = std::max(moves.theirs_max, m.theirs);
    moves.ours += m.ours != 0;
    moves.theirs += m.theirs != 0;
  }
  moves.max = std::max(moves.ours_max, moves.theirs_max);
  size_t deleted[2] = {0, 0}, added[2] = {0, 0}, conflict_faces = 0;
  for (uint8_t b : l.base_faces) {
    deleted[0] += (b & merge::kFaceEditedByOurs) != 0;
    deleted[1] += (b & merge::kFaceEditedByTheirs) != 0;
    conflict_faces += (b & merge::kFaceInConflict) != 0;
  }
  for (uint8_t b : l.ours_faces) added[0] += (b & merge::kFaceEditedByOurs) != 0;
  for (uint8_t b : l.theirs_faces) added[1] += (b & merge::kFaceEditedByTheirs) != 0;

  std::string merged_caption =
      result.clean() ? "merged (clean)"
                     : "merged (" + std::to_string(result.conflicts.size()) +
                           (result.conflicts.size() == 1 ? " conflict)" : " conflicts)");
  std::vector<Panel> panels;
  panels.push_back(panel(base, l.base_faces, l.base_vertices, moves.max, "base", base_face));
  panels.push_back(panel(ours, l.ours_faces, l.ours_vertices, moves.max, "ours", added_face));
  panels.push_back(panel(theirs, l.theirs_faces, l.theirs_vertices, moves.max, "theirs", added_face));
  panels.push_back(panel(result.mesh, l.merged_faces, l.merged_vertices, moves.max, "merged", added_face));
  panels.back().caption = merged_caption;
  if (l.merged_origins.size() != result.mesh.face_count())
    throw RenderError("three-way picture: the merge labels do not match the merged mesh");

  // Only what is there, so that the legend leaves the panels room on small images.
  std::vector<LegendEntry> legend;
  auto add = [&](size_t n, Rgba color, std::string label) {
    if (n) legend.push_back({color, std::move(label)});
  };
  auto vertices = [](size_t n, double largest) {
    return std::to_string(n) + (n == 1 ? " vertex" : " vertices") + " (max " + legend_number(largest) + ")";
  };
  add(added[0], kOursAddedGreen, "ours added: " + faces(added[0]));
  add(deleted[0], kOursDeletedRed, "ours deleted: " + faces(deleted[0]));
  add(moves.ours, kOursMovedBlue, "ours moved: " + vertices(moves.ours, moves.ours_max));
  add(added[1], kTheirsAddedGreen, "theirs added: " + faces(added[1]));
  add(deleted[1], kTheirsDeletedRed, "theirs deleted: " + faces(deleted[1]));
  add(moves.theirs, kTheirsMovedBlue, "theirs moved: " + vertices(moves.theirs, moves.theirs_max));
  if (legend.empty()) legend.push_back({kNeutralGray, "no edits on either side"});
  if (!result.clean())
    legend.push_back({kConflictYellow, std::to_string(result.conflicts.size()) +
                                           (result.conflicts.size() == 1 ? " conflict: " : " conflicts: ") +
                                           faces(conflict_faces) + " of base"});
  return render_with_close_ups(panels, legend, options);
}

}  // namespace mvcs::core::render
