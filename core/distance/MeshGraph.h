// The attributed graph of one mesh that the mesh edit distance is defined on and
// matching works on (thesis ch. 4.5): a node per vertex and per face, with the face-face
// (shared edge), face-vertex (corner) and vertex-vertex (edge) adjacencies, and each
// node's position and normal.
//
// Built from the plain arrays of core::Mesh without changing anything: non-manifold
// edges keep every face on them, repeated corners and degenerate faces stay as they
// are. Positions are in the mesh's own units; the matcher rescales distances itself.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

#include "core/Mesh.h"
#include "core/geometry/Vec3.h"

namespace mvcs::core::distance {

using geometry::Vec3;

struct MeshGraph {
  const Mesh* mesh = nullptr;  // not owned; must outlive the graph

  // Faces of each vertex, in face order (CSR).
  std::vector<uint32_t> vertex_face_offsets, vertex_faces;
  // Other vertices joined to each vertex by a face edge, sorted, unique (CSR).
  std::vector<uint32_t> vertex_neighbor_offsets, vertex_neighbors;
  // Faces that share an edge with each face (any orientation), sorted, unique (CSR).
  std::vector<uint32_t> face_neighbor_offsets, face_neighbors;

  std::vector<Vec3> face_centroids;  // mean of the corner positions (geometry::centroid)
  std::vector<Vec3> face_normals;    // unit Newell normal (geometry::normalized); zero for degenerate faces
  std::vector<Vec3> vertex_normals;  // unit mean of adjacent face normals; may be zero

  // Valence: the number of graph edges at a node.
  uint32_t face_valence(uint32_t f) const {
    return mesh->face_size(f) + (face_neighbor_offsets[f + 1] - face_neighbor_offsets[f]);
  }
  uint32_t vertex_valence(uint32_t v) const {
    return (vertex_face_offsets[v + 1] - vertex_face_offsets[v]) +
           (vertex_neighbor_offsets[v + 1] - vertex_neighbor_offsets[v]);
  }
  std::span<const uint32_t> faces_of(uint32_t v) const {
    return {vertex_faces.data() + vertex_face_offsets[v], vertex_faces.data() + vertex_face_offsets[v + 1]};
  }
  std::span<const uint32_t> neighbors_of_vertex(uint32_t v) const {
    return {vertex_neighbors.data() + vertex_neighbor_offsets[v],
            vertex_neighbors.data() + vertex_neighbor_offsets[v + 1]};
  }
  std::span<const uint32_t> neighbors_of_face(uint32_t f) const {
    return {face_neighbors.data() + face_neighbor_offsets[f], face_neighbors.data() + face_neighbor_offsets[f + 1]};
  }
  std::span<const uint32_t> corners(uint32_t f) const {
    return {mesh->corner_vertices.data() + mesh->face_offsets[f],
            mesh->corner_vertices.data() + mesh->face_offsets[f + 1]};
  }
  Vec3 position(uint32_t v) const { return geometry::position(*mesh, v); }
  uint32_t vertex_count() const { return static_cast<uint32_t>(mesh->vertex_count()); }
  uint32_t face_count() const { return static_cast<uint32_t>(mesh->face_count()); }

  // Sum of the lengths of all face edges and their number (for the unit-edge scale).
  double edge_length_sum = 0;
  uint64_t edge_count = 0;
};

// Whether a sorted list (a CSR row above) holds x.
inline bool sorted_contains(std::span<const uint32_t> list, uint32_t x) {
  return std::binary_search(list.begin(), list.end(), x);
}

// Builds the graph. Corner indices must be valid (core::mesh_problem() is empty).
MeshGraph build_mesh_graph(const Mesh& mesh);
// Both graphs, built on two threads when threads >= 2.
std::pair<MeshGraph, MeshGraph> build_mesh_graphs(const Mesh& a, const Mesh& b, unsigned threads);

}  // namespace mvcs::core::distance
