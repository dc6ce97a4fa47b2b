#include "core/render/ThreeWayPicture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/render/CloseUps.h"

namespace mvcs::core::render {
namespace {

using merge::VertexMove;


// Gray, or the colour of the side that moved the vertex (ours first).
Rgba vertex_color(const VertexMove& m, double max_move) {
  auto tint = [&](double d, Rgba side) { return move_color(side, std::isfinite(d) && max_move > 0 ? d / max_move : 1.0); };
  if (m.ours != 0) return tint(m.ours, kOurs);
  if (m.theirs != 0) return tint(m.theirs, kTheirs);
  return kNeutralGray;
}

// A face in the colour of the side that edited it (on base: replaced; elsewhere: made).
Rgba face_color(uint8_t b) {
  if (b & merge::kFaceInConflict) return kConflict;
  if (b & merge::kFaceEditedByOurs) return kOurs;
  if (b & merge::kFaceEditedByTheirs) return kTheirs;
  return kUseVertexColors;
}

Panel panel(const Mesh& mesh, const std::vector<uint8_t>& face_bits, const std::vector<VertexMove>& moves,
            double max_move, std::string caption, bool outline_conflicts) {
  if (face_bits.size() != mesh.face_count() || moves.size() != mesh.vertex_count())
    throw RenderError("three-way picture: the merge labels do not match the " + caption + " mesh (" +
                      std::to_string(face_bits.size()) + " face labels for " + std::to_string(mesh.face_count()) +
                      " faces, " + std::to_string(moves.size()) + " vertex labels for " +
                      std::to_string(mesh.vertex_count()) + " vertices)");
  Panel p;
  p.mesh = &mesh;
  p.face_colors.resize(mesh.face_count());
  p.vertex_colors.resize(mesh.vertex_count());
  p.caption = std::move(caption);
  p.close_up_focus.resize(mesh.face_count());
  for (size_t f = 0; f < face_bits.size(); ++f) {
    uint8_t b = face_bits[f];
    // A conflict over most of the mesh is its outline; inside it, each side's colours.
    if (outline_conflicts && (b & merge::kFaceInConflict)) {
      if (p.outline_faces.empty()) p.outline_faces.assign(mesh.face_count(), 0);
      p.outline_faces[f] = 1;
      b &= uint8_t(~merge::kFaceInConflict);
    }
    p.face_colors[f] = face_color(b);
    p.close_up_focus[f] = b & merge::kFaceInConflict                                   ? kFocusConflict
                          : b & (merge::kFaceEditedByOurs | merge::kFaceMovedByOurs)     ? kFocusFirstSide
                          : b & (merge::kFaceEditedByTheirs | merge::kFaceMovedByTheirs) ? kFocusSecondSide
                                                                                         : kFocusNone;
  }
  for (size_t v = 0; v < moves.size(); ++v) p.vertex_colors[v] = vertex_color(moves[v], max_move);
  return p;
}

}  // namespace

Image render_three_way(const Mesh& base, const Mesh& ours, const Mesh& theirs, const merge::MergeResult& result,
                       const RenderOptions& options) {
  const merge::MergeLabels& l = result.labels;
  double max_move = 0;  // the largest finite move of either side: one scale for both
  for (const VertexMove& m : l.base_vertices)
    for (double d : {m.ours, m.theirs})
      if (std::isfinite(d)) max_move = std::max(max_move, d);
  size_t conflict_faces = 0;
  for (uint8_t b : l.base_faces) conflict_faces += (b & merge::kFaceInConflict) != 0;

  std::string merged_caption =
      result.clean() ? "merged (clean)"
                     : "merged (" + std::to_string(result.conflicts.size()) +
                           (result.conflicts.size() == 1 ? " conflict)" : " conflicts)");
  std::vector<Panel> panels;
  const bool outline = conflict_faces > kConflictOutline * double(base.face_count());
  panels.push_back(panel(base, l.base_faces, l.base_vertices, max_move, "base: what each side changed", outline));
  panels.push_back(panel(ours, l.ours_faces, l.ours_vertices, max_move, "ours", outline));
  panels.push_back(panel(theirs, l.theirs_faces, l.theirs_vertices, max_move, "theirs", outline));
  panels.push_back(panel(result.mesh, l.merged_faces, l.merged_vertices, max_move, merged_caption, outline));
  if (l.merged_origins.size() != result.mesh.face_count())
    throw RenderError("three-way picture: the merge labels do not match the merged mesh");

  // The legend counts what is drawn in each side's colour (an edit inside a conflict is
  // yellow): faces on base and on the side's own mesh, moved vertices on base faces that
  // take vertex colours.
  const Panel& on_base = panels[0];
  auto drawn = [](const Panel& p, Rgba c) { return size_t(std::count(p.face_colors.begin(), p.face_colors.end(), c)); };
  size_t deleted[2] = {drawn(on_base, kOurs), drawn(on_base, kTheirs)};
  size_t added[2] = {drawn(panels[1], kOurs), drawn(panels[2], kTheirs)};
  std::vector<uint8_t> shows_moves(base.vertex_count(), 0);
  for (size_t f = 0; f < base.face_count(); ++f)
    if (on_base.face_colors[f].a == 0)
      for (uint32_t k = base.face_offsets[f]; k < base.face_offsets[f + 1]; ++k) shows_moves[base.corner_vertices[k]] = 1;
  size_t moved[2] = {0, 0};  // base vertices drawn in each side's colour (ours first)
  for (size_t v = 0; v < base.vertex_count(); ++v) {
    moved[0] += shows_moves[v] && l.base_vertices[v].ours != 0;
    moved[1] += shows_moves[v] && l.base_vertices[v].ours == 0 && l.base_vertices[v].theirs != 0;
  }
  // Only what is there, one line per side, in words.
  std::vector<LegendEntry> legend;
  auto side = [&](const char* name, Rgba color, size_t made, size_t replaced, size_t moved) {
    std::string text;
    auto part = [&](size_t n, const char* one, const char* many) {
      if (n) text += (text.empty() ? "" : ", ") + counted(n, one, many);
    };
    part(made, "face made", "faces made");
    part(replaced, "replaced", "replaced");
    part(moved, "vertex moved", "vertices moved");
    if (!text.empty()) legend.push_back({color, std::string(name) + ": " + text});
  };
  side("ours", kOurs, added[0], deleted[0], moved[0]);
  side("theirs", kTheirs, added[1], deleted[1], moved[1]);
  if (legend.empty()) legend.push_back({kNeutralGray, "no edits on either side"});
  if (!result.clean())
    legend.push_back({kConflict, std::to_string(result.conflicts.size()) +
                                     (result.conflicts.size() == 1 ? " conflict: " : " conflicts: ") +
                                     counted(conflict_faces, "face", "faces") + " of base both sides edited" +
                                     (conflict_faces == base.face_count() ? " (the whole mesh)"
                                      : outline                           ? " (outlined)"
                                                                          : "")});
  return render_with_close_ups(panels, legend, options);
}

}  // namespace mvcs::core::render
