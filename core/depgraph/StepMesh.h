// The mesh after each step of a summary level and how strongly the step changed it
// (thesis ch. 3.5: a vertex's distance to the surface the step deleted), for pictures of
// a summary (vcs/pictures/SummaryImages.h).
#pragma once

#include <cstdint>
#include <unordered_set>
#include <vector>

#include "core/Mesh.h"
#include "core/depgraph/Delta.h"
#include "core/depgraph/FaceInstances.h"
#include "core/depgraph/StepStats.h"

namespace mvcs::core::depgraph {

struct StepMesh {
  StepStats stats;  // what the step did, after its cancels
  // The faces present after the step, in instance order; corners at equal positions are
  // one vertex. Positions only: deltas carry no other attributes.
  Mesh mesh;
  std::vector<uint8_t> face_added;    // per face of `mesh`: the step added it
  std::vector<uint8_t> vertex_added;  // per vertex: a corner of a face the step added
  // Per vertex of an added face: its distance (input units) to the nearest face the step
  // deleted; 0 for the other vertices. Empty when the step deleted no surface.
  std::vector<double> strength;
};

// Applies the steps of a level one after the other, from the empty mesh. `deltas` and
// `faces` (resolve_faces(deltas)) must outlive it.
class StepMeshes {
 public:
  StepMeshes(const std::vector<Delta>& deltas, const FaceInstances& faces) : deltas_(deltas), faces_(faces) {}
  // The next step (delta indices, no repeats), applied to the mesh after the steps before it.
  StepMesh next(const std::vector<uint32_t>& step);

 private:
  const std::vector<Delta>& deltas_;
  const FaceInstances& faces_;
  std::unordered_set<uint32_t> live_;  // instances present after the steps so far
};

}  // namespace mvcs::core::depgraph
