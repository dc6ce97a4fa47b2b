#include "core/ObjRecords.h"

namespace mvcs::core {

void put_obj_vertex(OutputBuffer& out, const Mesh& m, size_t v, const ObjStyles& s) {
  out.put("v ");
  out.put_numbers(m.positions.data() + 3 * v, 3, s.positions);
  for (const Column& c : m.vertex_columns) {
    out.put(' ');
    out.put_number(c.values[v], s.columns);
  }
  out.put(s.eol);
}

void put_obj_texcoord(OutputBuffer& out, const Mesh& m, size_t t, const ObjStyles& s) {
  out.put("vt ");
  out.put_numbers(m.texcoords.data() + t * m.texcoord_dim, m.texcoord_dim, s.texcoords);
  out.put(s.eol);
}

void put_obj_normal(OutputBuffer& out, const Mesh& m, size_t n, const ObjStyles& s) {
  out.put("vn ");
  out.put_numbers(m.normals.data() + 3 * n, 3, s.normals);
  out.put(s.eol);
}

void put_obj_face(OutputBuffer& out, const Mesh& m, size_t f, const ObjStyles& s) {
  const bool has_t = !m.corner_texcoords.empty(), has_n = !m.corner_normals.empty();
  out.put('f');
  for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) {
    out.put(' ');
    out.put_uint(uint64_t(m.corner_vertices[c]) + 1);
    uint32_t t = has_t ? m.corner_texcoords[c] : kNone;
    uint32_t n = has_n ? m.corner_normals[c] : kNone;
    if (t != kNone) {
      out.put('/');
      out.put_uint(uint64_t(t) + 1);
    }
    if (n != kNone) {
      out.put(t != kNone ? "/" : "//");
      out.put_uint(uint64_t(n) + 1);
    }
  }
  out.put(s.eol);
}

void put_obj_polyline(OutputBuffer& out, const Mesh&, const Polyline& pl, const ObjStyles& s) {
  out.put('l');
  for (size_t i = 0; i < pl.vertices.size(); ++i) {
    out.put(' ');
    out.put_uint(uint64_t(pl.vertices[i]) + 1);
    if (!pl.texcoords.empty() && pl.texcoords[i] != kNone) {
      out.put('/');
      out.put_uint(uint64_t(pl.texcoords[i]) + 1);
    }
  }
  out.put(s.eol);
}

}  // namespace mvcs::core
