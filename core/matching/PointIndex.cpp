#include "core/matching/PointIndex.h"

#include <algorithm>
#include <cmath>
#include <nanoflann.hpp>

namespace mvcs::core::matching {

namespace {
bool finite(const Vec3& p) { return std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]); }
}  // namespace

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

PointIndex::PointIndex(std::vector<Vec3> points, std::vector<uint32_t> ids) : tree_(std::make_unique<Tree>()) {
  // NaN or infinite points would poison the tree's splits, so they are left out.
  for (size_t i = 0; i < points.size(); ++i)
    if (finite(points[i])) {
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
  if (tree_->points.empty() || k == 0 || !finite(q)) return hits;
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

}  // namespace mvcs::core::matching
