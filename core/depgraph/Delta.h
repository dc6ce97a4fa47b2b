// The input of 3DFlow (thesis ch. 3.4.1): one mesh delta per version of a mesh, oldest
// first. The position of a delta in its sequence is its time index; index 0 is the
// version that created the mesh (it deletes nothing).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/geometry/Vec3.h"

namespace mvcs::core::depgraph {

// A face's identity: equal keys are the same face (same corners at the same positions).
// The repository's face record digests (objects::RecordKey) are used as is.
struct FaceKey {
  uint64_t low = 0, high = 0;
  bool operator==(const FaceKey&) const = default;
};

// Faces with their corners' positions, in input units. Face i has corners
// [offsets[i], offsets[i+1]). Polygons of any size; faces of one or two corners count
// as points and segments (area 0).
struct DeltaFaces {
  std::vector<FaceKey> keys;
  std::vector<uint32_t> offsets{0};
  std::vector<geometry::Vec3> corners;
  size_t size() const { return keys.size(); }
  // The corners of face f.
  std::span<const geometry::Vec3> face(size_t f) const {
    return {corners.data() + offsets[f], corners.data() + offsets[f + 1]};
  }
};

// The faces a version deleted from the previous one and the faces it added.
struct Delta {
  DeltaFaces added;
  DeltaFaces deleted;
};

}  // namespace mvcs::core::depgraph
