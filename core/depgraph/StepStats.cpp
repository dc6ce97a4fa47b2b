#include "core/depgraph/StepStats.h"

#include <algorithm>
#include <unordered_set>

namespace mvcs::core::depgraph {

StepStats step_stats(const std::vector<Delta>& deltas, const FaceInstances& fi, const std::vector<uint32_t>& step) {
  StepStats s;
  std::unordered_set<uint32_t> in(step.begin(), step.end());
  auto grow = [&](uint32_t inst) {
    const auto& src = fi.source[inst];
    const DeltaFaces& fs = src.added ? deltas[src.delta].added : deltas[src.delta].deleted;
    for (uint32_t c = fs.offsets[src.face]; c < fs.offsets[src.face + 1]; ++c) {
      const auto& p = fs.corners[c];
      if (s.empty) {
        s.lo = s.hi = p;
        s.empty = false;
      }
      for (int k = 0; k < 3; ++k) s.lo[k] = std::min(s.lo[k], p[k]), s.hi[k] = std::max(s.hi[k], p[k]);
    }
  };
  for (uint32_t d : step) {
    for (uint32_t f : fi.added[d])
      if (fi.deleter[f] == kNoDelta || !in.count(fi.deleter[f])) {
        s.added.push_back(f);
        s.area_added += fi.area[f];
        grow(f);
      }
    for (uint32_t f : fi.deleted[d])
      if (fi.creator[f] == kNoDelta || !in.count(fi.creator[f])) {
        s.deleted.push_back(f);
        s.area_deleted += fi.area[f];
        grow(f);
      }
  }
  s.faces_added = s.added.size();
  s.faces_deleted = s.deleted.size();
  return s;
}

}  // namespace mvcs::core::depgraph
