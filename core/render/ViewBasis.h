// The orthonormal screen axes of a View, in mesh coordinates.
#pragma once

#include "core/geometry/Vec3.h"
#include "core/render/Renderer.h"

namespace mvcs::core::render {

struct ViewBasis {
  geometry::Vec3 right;  // screen +x
  geometry::Vec3 up;     // screen +y
  geometry::Vec3 back;   // towards the viewer (the camera looks along -back)
};

ViewBasis view_basis(View view);

}  // namespace mvcs::core::render
