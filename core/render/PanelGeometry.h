// One panel's mesh as flat triangle and line arrays in view coordinates, ready for
// glDrawArrays.
//
// View coordinates: x along the view's right axis, y along up, z towards the viewer, in
// mesh units, relative to the panel's reference point (its finite bounding box centre)
// so that float keeps the precision the doubles had. Faces with fewer than three
// corners or any corner that is not finite or beyond 1e30 (float range) are skipped and
// excluded from the bounds; polylines are ignored. Polygons are fans from their first
// corner.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry/Box.h"

#include "core/render/Renderer.h"
#include "core/render/ViewBasis.h"

namespace mvcs::core::render {

struct PanelGeometry {
  std::vector<float> triangle_xyz;         // 3 floats per triangle corner
  std::vector<std::uint8_t> triangle_rgba; // 4 bytes per triangle corner, lit
  geometry::Box box;                       // of the drawn faces' corners, view coordinates
  double typical_edge = 0;                 // median projected polygon side, mesh units
  size_t drawn_faces = 0;
  std::vector<float> ghost_lines;          // Panel::ghost's sides, as build_edges gives them
  std::vector<float> outline_lines;        // the boundary of Panel::outline_faces, likewise
  std::vector<float> marker_lines;         // a cross per Panel::marked_vertices and a line
                                           // per Panel::hedgehogs, likewise

  // Per-vertex view coordinates and whether the vertex is finite, for build_edges().
  std::vector<float> vertex_xyz;
  std::vector<std::uint8_t> vertex_finite;
};

// Validates the panel's colour arrays (RenderError on a size mismatch), lights each face
// with `light` (a unit vector in mesh coordinates, two-sided) and fills the triangles,
// and the ghost's lines. With Panel::frame set, the reference point is its centre and
// `box` its projected corners.
PanelGeometry build_faces(const Panel& panel, const ViewBasis& basis, const std::array<double, 3>& light);

// The distinct sides of the drawn polygons, 2 corners (3 floats each) per line; with
// `region` (one mark per face), only the sides on the boundary of the marked faces.
std::vector<float> build_edges(const Mesh& mesh, const PanelGeometry& geometry,
                               const std::vector<std::uint8_t>* region = nullptr);

}  // namespace mvcs::core::render
