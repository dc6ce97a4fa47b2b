// k-nearest-neighbour queries over a fixed set of 3D points (nanoflann's k-d tree).
// The index copies the points it is given; queries are const and may run concurrently.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/matching/MeshGraph.h"

namespace mvcs::core::matching {

class PointIndex {
 public:
  // Indexes `points`; ids[i] is what a query reports for points[i].
  PointIndex(std::vector<Vec3> points, std::vector<uint32_t> ids);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  struct Hit {
    uint32_t id;
    double distance;  // Euclidean, in the points' units
  };
  // Up to k nearest points to q, nearest first (ties by id). Non-finite points are never
  // returned; a non-finite query returns nothing.
  std::vector<Hit> nearest(const Vec3& q, size_t k) const;
  size_t size() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace mvcs::core::matching
