#include "core/MeshCheck.h"

namespace mvcs::core {
namespace {

std::string column_problem(const Column& c, size_t n, const char* kind) {
  if (!c.is_list) {
    if (c.values.size() != n) return std::string(kind) + " column '" + c.name + "' has wrong size";
    return "";
  }
  if (c.offsets.size() != n + 1 || c.offsets[0] != 0 || c.offsets.back() != c.values.size())
    return std::string(kind) + " list column '" + c.name + "' has bad offsets";
  for (size_t i = 0; i < n; ++i)
    if (c.offsets[i] > c.offsets[i + 1])
      return std::string(kind) + " list column '" + c.name + "' has bad offsets";
  return "";
}

std::string index_problem(const std::vector<uint32_t>& idx, size_t limit, bool none_ok,
                          const char* what) {
  for (uint32_t i : idx)
    if (i >= limit && !(none_ok && i == kNone))
      return std::string(what) + " index " + std::to_string(i) + " out of range";
  return "";
}

}  // namespace

std::string mesh_problem(const Mesh& m) {
  if (m.positions.size() % 3) return "positions not a multiple of 3";
  if (m.texcoord_dim < 1 || m.texcoord_dim > 3) return "texcoord dimension not 1..3";
  if (m.texcoords.size() % m.texcoord_dim) return "texcoords not a multiple of their dimension";
  if (m.normals.size() % 3) return "normals not a multiple of 3";
  if (m.face_offsets.empty() || m.face_offsets[0] != 0) return "face offsets must start at 0";
  for (size_t f = 0; f + 1 < m.face_offsets.size(); ++f)
    if (m.face_offsets[f] > m.face_offsets[f + 1]) return "face offsets decrease";
  if (m.face_offsets.back() != m.corner_vertices.size()) return "face offsets do not match corners";
  size_t corners = m.corner_count(), faces = m.face_count(), verts = m.vertex_count();
  if (!m.corner_texcoords.empty() && m.corner_texcoords.size() != corners)
    return "corner texcoords do not match corners";
  if (!m.corner_normals.empty() && m.corner_normals.size() != corners)
    return "corner normals do not match corners";
  for (auto* s : {&m.face_objects, &m.face_groups, &m.face_materials, &m.face_smoothing})
    if (!s->empty() && s->size() != faces) return "face state does not match faces";
  std::string p;
  if (!(p = index_problem(m.corner_vertices, verts, false, "vertex")).empty()) return p;
  if (!(p = index_problem(m.corner_texcoords, m.texcoord_count(), true, "texcoord")).empty()) return p;
  if (!(p = index_problem(m.corner_normals, m.normal_count(), true, "normal")).empty()) return p;
  for (auto* s : {&m.face_objects, &m.face_groups, &m.face_materials})
    if (!(p = index_problem(*s, m.names.size(), true, "name")).empty()) return p;
  for (const auto& c : m.vertex_columns)
    if (!(p = column_problem(c, verts, "vertex")).empty()) return p;
  for (const auto& c : m.face_columns)
    if (!(p = column_problem(c, faces, "face")).empty()) return p;
  for (const auto& l : m.polylines) {
    if (!(p = index_problem(l.vertices, verts, false, "polyline vertex")).empty()) return p;
    if (!l.texcoords.empty() && l.texcoords.size() != l.vertices.size())
      return "polyline texcoords do not match its vertices";
    if (!(p = index_problem(l.texcoords, m.texcoord_count(), true, "polyline texcoord")).empty())
      return p;
    for (uint32_t n : {l.object, l.group, l.material})
      if (n != kNone && n >= m.names.size()) return "polyline name index out of range";
  }
  return "";
}

}  // namespace mvcs::core
