#include "core/depgraph/StepStats.h"

#include <unordered_set>

namespace mvcs::core::depgraph {

StepStats step_stats(const std::vector<Delta>& deltas, const FaceInstances& fi, const std::vector<uint32_t>& step) {
  StepStats s;
  std::unordered_set<uint32_t> in(step.begin(), step.end());
  auto grow = [&](uint32_t inst) {
    for (const geometry::Vec3& p : fi.corners(deltas, inst)) s.box.add(p);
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
