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
#include <vector>

#include "core/depgraph/Delta.h"

namespace mvcs::core::depgraph {

inline constexpr uint32_t kNoDelta = 0xFFFFFFFFu;

struct FaceInstances {
  // Per instance.
  std::vector<uint32_t> creator;  // delta index that added it, or kNoDelta
  std::vector<uint32_t> deleter;  // delta index that deleted it, or kNoDelta
  std::vector<double> area;       // input units squared (fan triangulation)
  // Where its geometry is: delta index, whether in `added` (else `deleted`), face index.
  struct Source {
    uint32_t delta;
    bool added;
    uint32_t face;
  };
  std::vector<Source> source;
  // Per delta: the instances it added and deleted.
  std::vector<std::vector<uint32_t>> added, deleted;
  size_t size() const { return creator.size(); }
};

FaceInstances resolve_faces(const std::vector<Delta>& deltas);

// Area of face f of a face list (sum of its fan triangles), input units squared.
double face_area(const DeltaFaces& faces, size_t f);

}  // namespace mvcs::core::depgraph
