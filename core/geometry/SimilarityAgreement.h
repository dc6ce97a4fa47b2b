// Whether two similarity transforms agree on a region: they place every corner of `box`
// within `reach` of each other (and so, being affine, every point of the box). Units are
// the transforms' target units. Pure; the box must not be empty.
#pragma once

#include "core/geometry/Box.h"
#include "core/geometry/Similarity.h"

namespace mvcs::core::geometry {

inline bool agree_on(const Similarity& s, const Similarity& t, const Box& box, double reach) {
  for (int corner = 0; corner < 8; ++corner) {
    Vec3 p{corner & 1 ? box.hi[0] : box.lo[0], corner & 2 ? box.hi[1] : box.lo[1], corner & 4 ? box.hi[2] : box.lo[2]};
    if (distance(s.apply(p), t.apply(p)) > reach) return false;
  }
  return true;
}

}  // namespace mvcs::core::geometry
