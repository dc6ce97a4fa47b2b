#include "core/spatial/PointIndex.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

namespace mvcs::core::spatial {

struct PointIndex::Tree {
  std::vector<Vec3> points;
  std::vector<uint32_t> ids;
  // nanoflann's dataset adaptor interface.
  size_t kdtree_get_point_count() const { return points.size(); }
  double kdtree_get_pt(size_t i, size_t dim) const { return points[i][dim]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const { return false; }

  using KdTree = nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Tree>, Tree, 3, uint32_t>;
  std::unique_ptr<KdTree> index;
};

namespace {

// nanoflann's result-set interface over a caller's visit function.
struct BoundedVisit {
  double bound;
  void* visit;
  double (*call)(void*, uint32_t, double);
  const std::vector<uint32_t>* ids;
  void init() {}
  size_t size() const { return 0; }
  bool full() const { return true; }
  bool addPoint(double d2, uint32_t i) {
    double next = call(visit, (*ids)[i], d2);
    if (next < 0) return false;
    bound = std::min(bound, next);
    return true;
  }
  double worstDist() const { return bound; }
};

}  // namespace

PointIndex::PointIndex(std::vector<Vec3> points, std::vector<uint32_t> ids) : tree_(std::make_unique<Tree>()) {
  for (size_t i = 0; i < points.size(); ++i)
    if (geometry::is_finite(points[i])) {
      tree_->points.push_back(points[i]);
      tree_->ids.push_back(ids[i]);
    }
  tree_->index = std::make_unique<Tree::KdTree>(3, *tree_, nanoflann::KDTreeSingleIndexAdaptorParams(16));
  if (!tree_->points.empty()) tree_->index->buildIndex();
}

PointIndex::~PointIndex() = default;

size_t PointIndex::size() const { return tree_->points.size(); }

std::vector<PointIndex::Hit> PointIndex::nearest(const Vec3& q, size_t k) const {
  std::vector<Hit> hits;
  if (tree_->points.empty() || k == 0 || !geometry::is_finite(q)) return hits;
  k = std::min(k, tree_->points.size());
  std::vector<uint32_t> idx(k);
  std::vector<double> d2(k);
  size_t n = tree_->index->knnSearch(q.data(), k, idx.data(), d2.data());
  hits.reserve(n);
  for (size_t i = 0; i < n; ++i) hits.push_back({tree_->ids[idx[i]], std::sqrt(d2[i])});
  std::stable_sort(hits.begin(), hits.end(), [](const Hit& x, const Hit& y) {
    return x.distance != y.distance ? x.distance < y.distance : x.id < y.id;
  });
  return hits;
}

std::vector<PointIndex::Hit> PointIndex::within(const Vec3& q, double radius) const {
  std::vector<Hit> hits;
  if (tree_->points.empty() || !geometry::is_finite(q)) return hits;
  std::vector<std::pair<uint32_t, double>> found;
  tree_->index->radiusSearch(q.data(), radius * radius, found, nanoflann::SearchParams(32, 0, false));
  hits.reserve(found.size());
  for (const auto& [i, d2] : found) hits.push_back({tree_->ids[i], std::sqrt(d2)});
  return hits;
}

void PointIndex::search_with(const Vec3& q, double radius2, void* visit, double (*call)(void*, uint32_t, double)) const {
  if (tree_->points.empty() || !geometry::is_finite(q)) return;
  BoundedVisit v{radius2, visit, call, &tree_->ids};
  tree_->index->findNeighbors(v, q.data(), nanoflann::SearchParams(32, 0, false));
}

}  // namespace mvcs::core::spatial
