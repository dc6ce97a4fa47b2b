#include "core/render/ViewBasis.h"

#include <cmath>

namespace mvcs::core::render {

ViewBasis view_basis(View view) {
  switch (view) {
    case View::front: return {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    case View::side: return {{0, 0, -1}, {0, 1, 0}, {1, 0, 0}};
    case View::top: return {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}};
    case View::iso: break;
  }
  // Looking from (1,1,1) at the centre with +Y up: right = up x back, normalised.
  double b = 1 / std::sqrt(3.0);
  double r = 1 / std::sqrt(2.0);
  double u = 1 / std::sqrt(6.0);
  return {{r, 0, -r}, {-u, 2 * u, -u}, {b, b, b}};
}

}  // namespace mvcs::core::render
