// What one summary step did, as the merged delta of its deltas (ch. 3.4.1): faces a
// delta of the step adds and another deletes cancel.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "core/depgraph/Delta.h"
#include "core/depgraph/FaceInstances.h"

namespace mvcs::core::depgraph {

struct StepStats {
  size_t faces_added = 0, faces_deleted = 0;
  double area_added = 0, area_deleted = 0;  // input units squared
  // Bounding box of the faces the step adds or deletes, input units; empty (lo > hi)
  // when it changes none.
  std::array<double, 3> lo{0, 0, 0}, hi{0, 0, 0};
  bool empty = true;
  std::vector<uint32_t> added, deleted;  // the net instances (see FaceInstances)
};

// `step` lists delta indices (any order, no repeats).
StepStats step_stats(const std::vector<Delta>& deltas, const FaceInstances& faces, const std::vector<uint32_t>& step);

}  // namespace mvcs::core::depgraph
