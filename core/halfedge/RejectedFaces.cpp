#include "core/halfedge/RejectedFaces.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>

namespace mvcs::core::halfedge {

namespace {

using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

// add_face refused `corners` (all distinct, three or more): find which of OpenMesh's
// conditions failed, in the order it tests them per corner (vertex, then outgoing edge).
RejectedFace classify(const PolyMesh& m, const std::vector<PolyMesh::VertexHandle>& corners,
                      const std::vector<uint32_t>& face_of_om, uint32_t face) {
  RejectedFace r;
  r.face = face;
  size_t n = corners.size();
  for (size_t k = 0; k < n; ++k) {
    PolyMesh::VertexHandle v = corners[k], w = corners[(k + 1) % n];
    if (!m.is_boundary(v)) {
      r.reason = Rejection::bowtie_vertex;
      r.vertex = uint32_t(v.idx());
      return r;
    }
    PolyMesh::HalfedgeHandle h = m.find_halfedge(v, w);
    if (h.is_valid() && !m.is_boundary(h)) {
      r.reason = m.is_boundary(m.opposite_halfedge_handle(h)) ? Rejection::inconsistent_winding
                                                              : Rejection::nonmanifold_edge;
      r.edge = {uint32_t(v.idx()), uint32_t(w.idx())};
      r.neighbour = face_of_om[size_t(m.face_handle(h).idx())];
      return r;
    }
  }
  // Every corner is on the boundary and every edge free: the boundary loops at a vertex
  // could not be re-linked. That vertex is one where the face meets existing faces on
  // both of its edges that are not already next to each other around it.
  r.reason = Rejection::bowtie_vertex;
  r.vertex = uint32_t(corners[0].idx());
  for (size_t k = 0; k < n; ++k) {
    PolyMesh::HalfedgeHandle in = m.find_halfedge(corners[(k + n - 1) % n], corners[k]);
    PolyMesh::HalfedgeHandle out = m.find_halfedge(corners[k], corners[(k + 1) % n]);
    if (in.is_valid() && out.is_valid() && m.next_halfedge_handle(in) != out) {
      r.vertex = uint32_t(corners[k].idx());
      break;
    }
  }
  return r;
}

}  // namespace

const char* rejection_name(Rejection r) {
  switch (r) {
    case Rejection::too_few_corners: return "too_few_corners";
    case Rejection::repeated_vertex: return "repeated_vertex";
    case Rejection::inconsistent_winding: return "inconsistent_winding";
    case Rejection::nonmanifold_edge: return "nonmanifold_edge";
    case Rejection::bowtie_vertex: return "bowtie_vertex";
  }
  return "unknown";
}

std::vector<RejectedFace> halfedge_rejected_faces(const Mesh& mesh) {
  ::omerr().disable();
  PolyMesh m;
  m.reserve(mesh.vertex_count(), mesh.corner_count(), mesh.face_count());
  std::vector<PolyMesh::VertexHandle> vertex(mesh.vertex_count());
  for (size_t v = 0; v < mesh.vertex_count(); ++v) {
    const double* p = &mesh.positions[3 * v];
    vertex[v] = m.add_vertex(PolyMesh::Point(float(p[0]), float(p[1]), float(p[2])));
  }
  std::vector<RejectedFace> out;
  std::vector<uint32_t> face_of_om;  // OpenMesh face index -> our face index
  face_of_om.reserve(mesh.face_count());
  std::vector<PolyMesh::VertexHandle> corners;
  std::vector<uint32_t> sorted;
  for (size_t f = 0; f < mesh.face_count(); ++f) {
    uint32_t b = mesh.face_offsets[f], e = mesh.face_offsets[f + 1];
    if (e - b < 3) {
      out.push_back({uint32_t(f), Rejection::too_few_corners});
      continue;
    }
    sorted.assign(mesh.corner_vertices.begin() + b, mesh.corner_vertices.begin() + e);
    std::sort(sorted.begin(), sorted.end());
    if (auto dup = std::adjacent_find(sorted.begin(), sorted.end()); dup != sorted.end()) {
      RejectedFace r{uint32_t(f), Rejection::repeated_vertex};
      r.vertex = *dup;
      out.push_back(r);
      continue;
    }
    corners.clear();
    for (uint32_t k = b; k < e; ++k) corners.push_back(vertex[mesh.corner_vertices[k]]);
    if (m.add_face(corners).is_valid()) face_of_om.push_back(uint32_t(f));
    else out.push_back(classify(m, corners, face_of_om, uint32_t(f)));
  }
  return out;
}

}  // namespace mvcs::core::halfedge
