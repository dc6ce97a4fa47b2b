// The regular form of each OBJ record (one `v`, `vt`, `vn`, `f` or `l` line), shared by
// the canonical writer (core/ObjFormat.h) and the layout writer (core/layout/ObjLayout.h):
// keyword, one blank before each value, numbers in the stream's style, corners as v,
// v/vt, v//vn or v/vt/vn with positive 1-based indices, then `eol`.
#pragma once

#include <string_view>

#include "core/Mesh.h"
#include "core/OutputBuffer.h"
#include "core/layout/NumberStyle.h"

namespace mvcs::core {

struct ObjStyles {
  layout::NumberStyle positions, columns, texcoords, normals;
  std::string_view eol = "\n";
};

void put_obj_vertex(OutputBuffer& out, const Mesh& m, size_t v, const ObjStyles& s);
void put_obj_texcoord(OutputBuffer& out, const Mesh& m, size_t t, const ObjStyles& s);
void put_obj_normal(OutputBuffer& out, const Mesh& m, size_t n, const ObjStyles& s);
void put_obj_face(OutputBuffer& out, const Mesh& m, size_t f, const ObjStyles& s);
void put_obj_polyline(OutputBuffer& out, const Mesh& m, const Polyline& pl, const ObjStyles& s);

}  // namespace mvcs::core
