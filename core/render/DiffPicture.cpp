#include "core/render/DiffPicture.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "core/render/CloseUps.h"

namespace mvcs::core::render {

Image render_two_way(const Mesh& original, const Mesh& b, const matching::MeshDiff& d, const RenderOptions& options,
                     const std::string& caption_a, const std::string& caption_b, const std::string& alignment) {
  // A transformed mesh is drawn with the original in the derivative's frame, so that the
  // colours and the camera show the edit, not the turn or the unit change.
  std::optional<Mesh> aligned;
  if (!d.alignment.empty())
    aligned = matching::aligned_mesh(distance::build_mesh_graph(original), distance::build_mesh_graph(b), d.alignment);
  const Mesh& a = aligned ? *aligned : original;
  Panel pa{&a, std::vector<Rgba>(a.face_count(), kUseVertexColors), std::vector<Rgba>(a.vertex_count(), kNeutralGray),
           caption_a};
  Panel pb{&b, std::vector<Rgba>(b.face_count(), kUseVertexColors), std::vector<Rgba>(b.vertex_count(), kNeutralGray),
           caption_b};
  // Saturation is proportional to the move; the largest move is full blue, in the whole
  // picture and, in a close-up, the largest move of its region.
  pa.vertex_amounts.assign(a.vertex_count(), 0);
  pb.vertex_amounts.assign(b.vertex_count(), 0);
  pa.amount_color = pb.amount_color = kMovedBlue;
  for (const auto& m : d.vertices_moved) {
    pa.vertex_amounts[m.a] = pb.vertex_amounts[m.b] = std::isfinite(m.distance) ? m.distance : INFINITY;
    if (d.max_move > 0) {
      double t = std::isfinite(m.distance) ? m.distance / d.max_move : 1.0;
      pa.vertex_colors[m.a] = pb.vertex_colors[m.b] = blend(kNeutralGray, kMovedBlue, t);
    }
  }
  // A moved corner changes a face's normals too; the move is the news there, so orange
  // marks only faces whose attributes changed while their corners stayed put.
  std::vector<uint8_t> moved_a(a.vertex_count(), 0);
  for (const auto& m : d.vertices_moved) moved_a[m.a] = 1;
  for (const auto& [fa, fb] : d.faces_attributes_changed) {
    bool moved = false;
    for (uint32_t k = a.face_offsets[fa]; k < a.face_offsets[fa + 1]; ++k) moved |= moved_a[a.corner_vertices[k]] != 0;
    if (!moved) pa.face_colors[fa] = pb.face_colors[fb] = kAttributeOrange;
  }
  for (uint32_t f : d.faces_deleted) pa.face_colors[f] = kDeletedRed;
  for (uint32_t f : d.faces_added) pb.face_colors[f] = kAddedGreen;

  std::vector<LegendEntry> legend;
  legend.push_back({kDeletedRed, "deleted: " + std::to_string(d.faces_deleted.size()) + " faces"});
  legend.push_back({kAddedGreen, "added: " + std::to_string(d.faces_added.size()) + " faces"});
  legend.push_back({kMovedBlue, "moved: " + std::to_string(d.vertices_moved.size()) + " vertices (max " +
                                    legend_number(d.max_move) + ")"});
  if (!d.faces_attributes_changed.empty())
    legend.push_back({kAttributeOrange, "attributes: " + std::to_string(d.faces_attributes_changed.size()) + " faces"});
  if (!alignment.empty()) legend.push_back({kNeutralGray, alignment});
  return render_with_close_ups({pa, pb}, legend, options);
}

}  // namespace mvcs::core::render
