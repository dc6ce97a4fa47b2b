// Faces of a delta sequence resolved to instances: one instance per face that a delta
// added (or, for a face deleted without having been added, per deletion), so that every
// instance has at most one creator and one deleter. Merging deltas (ch. 3.4.1) cancels
// exactly the instances whose creator and deleter are both merged.
//
// A deleted key is matched to the latest live instance with that key; duplicate faces
// (equal keys) are therefore a multiset, as the repository stores them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/depgraph/Delta.h"

namespace mvcs::core::depgraph {

inline constexpr uint32_t kNoDelta = 0xFFFFFFFFu;

struct FaceInstances {
  // Per instance.
  std::vector<uint32_t> creator;  // delta index that added it, or kNoDelta
  std::vector<uint32_t> deleter;  // delta index that deleted it, or kNoDelta
  std::vector<double> area;       // input units squared (geometry::area)
  // Where its geometry is: delta index, whether in `added` (else `deleted`), face index.
  struct Source {
    uint32_t delta;
    bool added;
    uint32_t face;
  };
  std::vector<Source> source;
  // The corners of an instance, from the deltas it was resolved from.
  std::span<const geometry::Vec3> corners(const std::vector<Delta>& deltas, uint32_t instance) const {
    const Source& s = source[instance];
    return (s.added ? deltas[s.delta].added : deltas[s.delta].deleted).face(s.face);
  }
  // Per delta: the instances it added and deleted.
  std::vector<std::vector<uint32_t>> added, deleted;
  size_t size() const { return creator.size(); }
};

FaceInstances resolve_faces(const std::vector<Delta>& deltas);

}  // namespace mvcs::core::depgraph
