// The orthonormal screen axes of a View, in mesh coordinates.
#pragma once

#include <array>

#include "core/render/Renderer.h"

namespace mvcs::core::render {

struct ViewBasis {
  std::array<double, 3> right;  // screen +x
  std::array<double, 3> up;     // screen +y
  std::array<double, 3> back;   // towards the viewer (the camera looks along -back)
};

ViewBasis view_basis(View view);

inline double dot(const std::array<double, 3>& a, const double* p) { return a[0] * p[0] + a[1] * p[1] + a[2] * p[2]; }

}  // namespace mvcs::core::render
