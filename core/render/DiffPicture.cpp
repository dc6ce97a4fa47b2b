#include "core/render/DiffPicture.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "core/geometry/Box.h"
#include "core/render/CloseUps.h"
#include "core/spatial/PointIndex.h"
#include "core/render/UvLayout.h"

namespace mvcs::core::render {
namespace {

// Merged and split vertices: a vertex a lost, or b gained, where the other mesh has a
// vertex (within a millionth of the diagonal: a weld, not a new point). Marks them and
// the vertex they sit on; returns how many were lost or gained.
size_t mark_welds(const Mesh& a, const Mesh& b, const matching::MeshDiff& d, Panel& pa, Panel& pb) {
  auto index = [](const Mesh& m) {
    std::vector<geometry::Vec3> points;
    std::vector<uint32_t> ids;
    for (uint32_t v = 0; v < m.vertex_count(); ++v) points.push_back(geometry::position(m, v)), ids.push_back(v);
    return std::make_unique<spatial::PointIndex>(std::move(points), std::move(ids));
  };
  geometry::Box box;
  for (uint32_t v = 0; v < b.vertex_count(); ++v) box.add(geometry::position(b, v));
  const double eps = 1e-6 * box.diagonal();
  size_t welds = 0;
  auto mark = [&](const std::vector<uint32_t>& gone, const Mesh& from, const Mesh& other, Panel& on, Panel& on_other) {
    if (gone.empty() || other.vertex_count() == 0) return;
    auto tree = index(other);
    for (uint32_t v : gone) {
      auto hits = tree->nearest(geometry::position(from, v), 1);
      if (hits.empty() || hits[0].distance > eps) continue;
      on.marked_vertices.push_back(v);
      on_other.marked_vertices.push_back(hits[0].id);
      ++welds;
    }
  };
  mark(d.vertices_deleted, a, b, pa, pb);
  mark(d.vertices_added, b, a, pb, pa);
  return welds;
}

// The corner normals of face f with their corners' vertices, in face order (empty when
// the mesh has none there).
std::vector<std::pair<uint32_t, geometry::Vec3>> corner_normals(const Mesh& m, uint32_t f) {
  std::vector<std::pair<uint32_t, geometry::Vec3>> out;
  if (m.corner_normals.empty()) return out;
  for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
    if (const size_t n = m.corner_normals[k]; n != kNone && 3 * n + 2 < m.normals.size())
      out.push_back({m.corner_vertices[k], {m.normals[3 * n], m.normals[3 * n + 1], m.normals[3 * n + 2]}});
  return out;
}

// Normal changes have no shape to see: each attribute-only face whose normals changed
// gets them drawn as hedgehog lines, before on a's side and after on b's. Returns how
// many faces that is.
size_t draw_changed_normals(const Mesh& a, const Mesh& b, const std::vector<std::pair<uint32_t, uint32_t>>& faces,
                            Panel& pa, Panel& pb) {
  auto normals_only = [](const std::vector<std::pair<uint32_t, geometry::Vec3>>& corners) {
    std::vector<geometry::Vec3> out;
    for (const auto& c : corners) out.push_back(c.second);
    std::sort(out.begin(), out.end());  // as a set: the matched face may start elsewhere
    return out;
  };
  size_t changed = 0;
  for (const auto& [fa, fb] : faces) {
    const auto na = corner_normals(a, fa), nb = corner_normals(b, fb);
    if (normals_only(na) == normals_only(nb)) continue;
    ++changed;
    pa.hedgehogs.insert(pa.hedgehogs.end(), na.begin(), na.end());
    pb.hedgehogs.insert(pb.hedgehogs.end(), nb.begin(), nb.end());
  }
  return changed;
}

}  // namespace

Image render_two_way(const Mesh& original, const Mesh& b, const matching::MeshDiff& d, const RenderOptions& options,
                     const std::string& caption_a, const std::string& caption_b, const std::string& alignment) {
  // A transformed mesh is drawn with the original in the derivative's frame, so that the
  // colours and the camera show the edit, not the turn or the unit change.
  std::optional<Mesh> aligned;
  if (!d.alignment.empty())
    aligned = matching::aligned_mesh(distance::build_mesh_graph(original), distance::build_mesh_graph(b), d.alignment);
  const Mesh& a = aligned ? *aligned : original;
  auto side = [](const Mesh& m, const std::string& caption) {
    Panel p;
    p.mesh = &m;
    p.face_colors.assign(m.face_count(), kUseVertexColors);
    p.vertex_colors.assign(m.vertex_count(), kNeutralGray);
    p.caption = caption;
    return p;
  };
  Panel pa = side(a, caption_a), pb = side(b, caption_b);
  // Saturation grows with the move from a floor (move_color); the largest move is full
  // blue, in the whole picture and, in a close-up, the largest move of its region.
  pa.vertex_amounts.assign(a.vertex_count(), 0);
  pb.vertex_amounts.assign(b.vertex_count(), 0);
  pa.amount_color = pb.amount_color = kMoved;
  for (const auto& m : d.vertices_moved) {
    pa.vertex_amounts[m.a] = pb.vertex_amounts[m.b] = std::isfinite(m.distance) ? m.distance : INFINITY;
    if (d.max_move > 0) {
      double t = std::isfinite(m.distance) ? m.distance / d.max_move : 1.0;
      pa.vertex_colors[m.a] = pb.vertex_colors[m.b] = move_color(kMoved, t);
    }
  }
  // A moved corner changes a face's normals too; the move is the news there, so purple
  // marks only faces whose attributes changed while their corners stayed put.
  std::vector<std::pair<uint32_t, uint32_t>> attribute_only;
  std::vector<uint8_t> moved_a(a.vertex_count(), 0);
  for (const auto& m : d.vertices_moved) moved_a[m.a] = 1;
  for (const auto& [fa, fb] : d.faces_attributes_changed) {
    bool moved = false;
    for (uint32_t k = a.face_offsets[fa]; k < a.face_offsets[fa + 1]; ++k) moved |= moved_a[a.corner_vertices[k]] != 0;
    if (moved) continue;
    pa.face_colors[fa] = pb.face_colors[fb] = kAttributes;
    attribute_only.push_back({fa, fb});
  }
  for (uint32_t f : d.faces_deleted) pa.face_colors[f] = kDeleted;
  for (uint32_t f : d.faces_added) pb.face_colors[f] = kAdded;
  const size_t welds = mark_welds(a, b, d, pa, pb);
  // Beside a change of shape, recomputed normals (Blender's round an edit) would bury
  // it in lines: hedgehogs are for diffs whose only change is attributes.
  const bool attributes_only = d.faces_deleted.empty() && d.faces_added.empty() && d.vertices_moved.empty();
  const size_t normals = attributes_only ? draw_changed_normals(a, b, attribute_only, pa, pb) : 0;
  // Close-ups go to changes of shape before changes of attributes only.
  for (Panel* p : {&pa, &pb}) {
    p->close_up_focus.assign(p->mesh->face_count(), kFocusNone);
    for (size_t f = 0; f < p->mesh->face_count(); ++f) {
      const Rgba c = p->face_colors[f];
      if (c == kAttributes) p->close_up_focus[f] = kFocusMinor;
      else if (c.a != 0) p->close_up_focus[f] = kFocusFirstSide;
      else
        for (uint32_t k = p->mesh->face_offsets[f]; k < p->mesh->face_offsets[f + 1]; ++k)
          if (p->vertex_amounts[p->mesh->corner_vertices[k]] > 0) p->close_up_focus[f] = kFocusFirstSide;
    }
  }

  // Only what the picture shows, each in words.
  std::vector<LegendEntry> legend;
  if (!d.faces_deleted.empty())
    legend.push_back({kDeleted, "deleted: " + counted(d.faces_deleted.size(), "face", "faces") + ", on " + caption_a});
  if (!d.faces_added.empty())
    legend.push_back({kAdded, "added: " + counted(d.faces_added.size(), "face", "faces") + ", on " + caption_b});
  if (!d.vertices_moved.empty())
    legend.push_back({kMoved, "moved: " + counted(d.vertices_moved.size(), "vertex", "vertices") + ", up to " +
                                  legend_number(d.max_move) + " (deeper = farther)"});
  if (welds)
    legend.push_back({kMarkBlack, "merged or split: " + counted(welds, "vertex", "vertices") + ", marked with crosses"});
  if (normals)
    legend.push_back({kMarkBlack, "normals changed: " + counted(normals, "face", "faces") + ", drawn as lines"});
  // A uv change has no shape to see: its texture-space layout gets a row of its own.
  const bool uv_row = options.width >= 480 && options.height >= 480 && has_uv_view(a, b, attribute_only);
  if (!attribute_only.empty())
    legend.push_back({kAttributes, "uv, normals or material changed: " + counted(attribute_only.size(), "face", "faces") +
                                       ", shape kept" + (uv_row ? " (uv below)" : "")});
  if (legend.empty()) legend.push_back({kNeutralGray, "no changes"});
  if (!alignment.empty()) legend.push_back({kNeutralGray, alignment});
  if (!uv_row) return render_with_close_ups({pa, pb}, legend, options);
  RenderOptions top = options;
  const int uv_h = int(options.height * kUvRow);
  top.height -= uv_h;
  top.text_scale = options.text_scale > 0 ? options.text_scale : 2;
  Image out;
  out.width = options.width, out.height = options.height;
  out.rgba.assign(size_t(out.width) * size_t(out.height) * 4, 255);
  paste(out, render_with_close_ups({pa, pb}, legend, top), 0);
  paste(out, render_uv_layout(a, b, attribute_only, caption_a, caption_b, options.width, uv_h, top.text_scale,
                              options.text_boxes, top.height),
        top.height);
  return out;
}

}  // namespace mvcs::core::render
