#include "core/depgraph/StepMesh.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/distance/TriangleDistance.h"
#include "core/geometry/MeshBuilder.h"
#include "core/geometry/Polygon.h"
#include "core/spatial/PointIndex.h"

namespace mvcs::core::depgraph {
namespace {

using geometry::Triangle;
using geometry::Vec3;

// The deleted faces' fan triangles, with an index over their centroids.
class DeletedSurface {
 public:
  DeletedSurface(const std::vector<Delta>& deltas, const FaceInstances& faces, const std::vector<uint32_t>& deleted) {
    std::vector<Vec3> centroids;
    for (uint32_t f : deleted) {
      auto c = faces.corners(deltas, f);
      geometry::for_each_fan_triangle(uint32_t(c.size()), [&](uint32_t i, uint32_t j, uint32_t k) {
        const Triangle t{c[i], c[j], c[k]};
        const Vec3 centre = geometry::centroid(t);
        for (const Vec3& p : t) max_radius_ = std::max(max_radius_, geometry::distance(p, centre));
        tris_.push_back(t);
        centroids.push_back(centre);
      });
    }
    std::vector<uint32_t> ids(tris_.size());
    for (uint32_t i = 0; i < ids.size(); ++i) ids[i] = i;
    index_ = std::make_unique<spatial::PointIndex>(std::move(centroids), std::move(ids));
  }
  bool empty() const { return tris_.empty(); }

  // Nearest centroids first; any triangle closer than the best found so far has its
  // centroid within best + max_radius.
  double distance_to(const Vec3& p) const {
    double best = INFINITY;
    for (const auto& hit : index_->nearest(p, 8)) best = std::min(best, std::sqrt(distance::point_triangle_distance2(p, tris_[hit.id])));
    for (const auto& hit : index_->within(p, best + max_radius_))
      best = std::min(best, std::sqrt(distance::point_triangle_distance2(p, tris_[hit.id])));
    return best;
  }

 private:
  std::vector<Triangle> tris_;
  double max_radius_ = 0;
  std::unique_ptr<spatial::PointIndex> index_;
};

}  // namespace

StepMesh StepMeshes::next(const std::vector<uint32_t>& step) {
  StepMesh out;
  out.stats = step_stats(deltas_, faces_, step);
  for (uint32_t f : out.stats.deleted) live_.erase(f);
  for (uint32_t f : out.stats.added) live_.insert(f);
  std::unordered_set<uint32_t> added(out.stats.added.begin(), out.stats.added.end());

  std::vector<uint32_t> order(live_.begin(), live_.end());
  std::sort(order.begin(), order.end());
  const Mesh nothing;
  geometry::MeshBuilder mesh(nothing);
  std::map<Vec3, uint32_t> vindex;
  std::vector<uint32_t> corners;
  for (uint32_t f : order) {
    const bool is_added = added.count(f);
    corners.clear();
    for (const Vec3& p : faces_.corners(deltas_, f)) {
      auto [it, fresh] = vindex.try_emplace(p, 0);
      if (fresh) {
        it->second = mesh.add_vertex(p);
        out.vertex_added.push_back(0);
      }
      if (is_added) out.vertex_added[it->second] = 1;
      corners.push_back(it->second);
    }
    mesh.add_face(corners);
    out.face_added.push_back(is_added);
  }
  out.mesh = mesh.finish();
  const Mesh& m = out.mesh;
  DeletedSurface surface(deltas_, faces_, out.stats.deleted);
  if (!surface.empty()) {
    out.strength.assign(m.vertex_count(), 0);
    for (uint32_t v = 0; v < m.vertex_count(); ++v)
      if (out.vertex_added[v]) out.strength[v] = surface.distance_to(geometry::position(m, v));
  }
  return out;
}

}  // namespace mvcs::core::depgraph
