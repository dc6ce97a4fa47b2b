// Mesh lint: what an artist may want to hear about before committing, without repairing
// anything (core/Mesh.h keeps all of it, by contract).
//
//   NaN coordinates       vertices with a NaN x, y or z: renderers and tools break on them
//   non-manifold edges    undirected edges shared by more than two faces
//   degenerate faces      faces with fewer than three distinct vertices, or zero area
//                         (Newell normal no longer than area_epsilon times the squared
//                         bounding-box diagonal)
//   unreferenced vertices vertices no face or polyline uses
// Only NaN is an error (the pre-commit sample hook refuses it); the rest are warnings.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/Mesh.h"

namespace mvcs::core {

struct LintOptions {
  double area_epsilon = 1e-14;  // relative to the squared bounding-box diagonal
  size_t max_examples = 5;      // indices kept per finding
};

struct LintReport {
  size_t nan_vertices = 0, nonmanifold_edges = 0, degenerate_faces = 0, unreferenced_vertices = 0;
  // The first few offenders: vertex indices, edges as vertex pairs, face indices.
  std::vector<uint32_t> nan_examples, degenerate_examples, unreferenced_examples;
  std::vector<std::pair<uint32_t, uint32_t>> nonmanifold_examples;
  bool has_errors() const { return nan_vertices > 0; }
  bool clean() const { return !nan_vertices && !nonmanifold_edges && !degenerate_faces && !unreferenced_vertices; }
};

LintReport lint_mesh(const Mesh& mesh, const LintOptions& options = {});

}  // namespace mvcs::core
