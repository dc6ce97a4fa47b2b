// What one summary step did, as the merged delta of its deltas (ch. 3.4.1): faces a
// delta of the step adds and another deletes cancel.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry/Box.h"
#include "core/depgraph/Delta.h"
#include "core/depgraph/FaceInstances.h"

namespace mvcs::core::depgraph {

struct StepStats {
  size_t faces_added = 0, faces_deleted = 0;
  double area_added = 0, area_deleted = 0;  // input units squared
  // Box of the corners of the faces the step adds or deletes, input units; empty when it
  // changes none.
  geometry::Box box;
  std::vector<uint32_t> added, deleted;  // the net instances (see FaceInstances)
};

// `step` lists delta indices (any order, no repeats).
StepStats step_stats(const std::vector<Delta>& deltas, const FaceInstances& faces, const std::vector<uint32_t>& step);

}  // namespace mvcs::core::depgraph
