// Levels of detail from a contraction order (thesis ch. 3.4.4 and 3.5).
#pragma once

#include <cstdint>
#include <vector>

#include "core/depgraph/Summarize.h"

namespace mvcs::core::depgraph {

// The summary at `steps` steps (clamped to 1..deltas; empty for no deltas): the last
// steps-1 contractions undone, in reverse order. Each step lists its delta indices in
// ascending order; steps are in order, each after every step it depends on. Every level
// partitions 0..deltas-1.
std::vector<std::vector<uint32_t>> level(const Summary& summary, size_t steps);

// The levels shown by default: log scale (all, half, quarter, ... down to 1), every
// count from 2 to 20, and the odd counts from 21 to 49; only counts up to `deltas`,
// from most steps to fewest, without repeats.
std::vector<size_t> displayed_levels(size_t deltas);

}  // namespace mvcs::core::depgraph
