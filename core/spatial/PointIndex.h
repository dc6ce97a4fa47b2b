// The one spatial index of the cores: a k-d tree (nanoflann) over a fixed set of 3D
// points, with k-nearest, radius and branch-and-bound queries.
//
// Contract
// - The index copies the points; each point carries a caller's id, which every query
//   reports. Non-finite points are left out (they would poison the tree's splits) and are
//   never reported; a non-finite query point finds nothing.
// - Distances are Euclidean, in the points' units. The same points in the same order
//   give the same tree, so queries are deterministic.
// - Queries are const and may run concurrently from several threads.
#pragma once

#include <cstdint>
#include <memory>
#include <type_traits>
#include <vector>

#include "core/geometry/Vec3.h"

namespace mvcs::core::spatial {

using geometry::Vec3;

class PointIndex {
 public:
  // Indexes `points`; ids[i] is what a query reports for points[i] (ids.size() must be
  // points.size()).
  PointIndex(std::vector<Vec3> points, std::vector<uint32_t> ids);
  ~PointIndex();
  PointIndex(const PointIndex&) = delete;
  PointIndex& operator=(const PointIndex&) = delete;

  struct Hit {
    uint32_t id;
    double distance;
  };

  // Up to k nearest points to q, nearest first (ties by id).
  std::vector<Hit> nearest(const Vec3& q, size_t k) const;

  // Every point closer than `radius` to q (strictly), in no particular order.
  std::vector<Hit> within(const Vec3& q, double radius) const;

  // Branch and bound: offers visit(id, distance2) the points whose squared distance to q
  // is below a bound, starting at `radius2`. visit returns the new bound (at most the old
  // one: it shrinks as better answers come in), or a negative number to end the search.
  // The tree skips whole cells beyond the bound; a cell's points are offered against the
  // bound as it was when the cell was entered, so visit must test them itself if it
  // shrinks the bound.
  template <class Visit>
  void search(const Vec3& q, double radius2, Visit&& visit) const {
    using V = std::remove_reference_t<Visit>;
    search_with(q, radius2, const_cast<void*>(static_cast<const void*>(&visit)),
                [](void* v, uint32_t id, double d2) { return (*static_cast<V*>(v))(id, d2); });
  }

  size_t size() const;

 private:
  void search_with(const Vec3& q, double radius2, void* visit, double (*call)(void*, uint32_t, double)) const;

  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace mvcs::core::spatial
