#include "core/crosscomp/Touching.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

#include "core/distance/TriangleDistance.h"
#include "core/geometry/Box.h"

namespace mvcs::core::crosscomp {
namespace {

std::vector<geometry::Vec3> corners_of(const Mesh& m, uint32_t f) {
  std::vector<geometry::Vec3> out;
  for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k)
    out.push_back(geometry::position(m, m.corner_vertices[k]));
  return out;
}

}  // namespace

std::vector<std::vector<size_t>> touching_snapshots(const std::vector<Workflow>& workflows, const Labels& labels,
                                                    const geometry::Vec3& point, double radius) {
  std::unordered_set<uint32_t> region;
  for (size_t w = 0; w < workflows.size(); ++w)
    for (size_t s = 0; s < workflows[w].snapshots.size(); ++s) {
      if (s && workflows[w].snapshots[s] == workflows[w].snapshots[s - 1]) continue;
      const Mesh& m = *workflows[w].snapshots[s];
      for (uint32_t f = 0; f < m.face_count(); ++f)
        if (distance::polygon_point_distance(corners_of(m, f), point) <= radius) region.insert(labels.label[w][s][f]);
    }
  std::vector<std::vector<size_t>> out(workflows.size());
  for (size_t w = 0; w < workflows.size(); ++w) {
    const auto& snaps = workflows[w].snapshots;
    for (size_t s = 1; s < snaps.size(); ++s) {
      if (snaps[s] == snaps[s - 1]) continue;
      std::unordered_map<uint32_t, uint32_t> before;  // label -> face in snapshot s-1
      for (uint32_t f = 0; f < labels.label[w][s - 1].size(); ++f)
        if (region.count(labels.label[w][s - 1][f])) before.emplace(labels.label[w][s - 1][f], f);
      bool touches = false;
      for (uint32_t f = 0; f < labels.label[w][s].size() && !touches; ++f) {
        uint32_t l = labels.label[w][s][f];
        if (!region.count(l)) continue;
        auto it = before.find(l);
        touches = it == before.end() || corners_of(*snaps[s], f) != corners_of(*snaps[s - 1], it->second);
        if (it != before.end()) before.erase(it);
      }
      if (touches || !before.empty()) out[w].push_back(s);  // changed, added, or deleted
    }
  }
  return out;
}

double default_touch_radius(const std::vector<Workflow>& workflows) {
  geometry::Box box;
  for (const auto& w : workflows)
    for (const Mesh* m : w.snapshots)
      for (uint32_t v = 0; v < m->vertex_count(); ++v) box.add(geometry::position(*m, v));
  return 0.05 * box.diagonal();
}

}  // namespace mvcs::core::crosscomp
