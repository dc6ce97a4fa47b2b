#include "objects/RecordCopy.h"

#include "objects/CorruptObject.h"
#include "objects/MeshRecordCodec.h"

namespace mvcs::objects {
using core::Column;
using core::kNone;
using core::Mesh;

Mesh header_of(const Mesh& m) {
  Mesh h;
  h.take_file_fields(m);
  h.texcoord_dim = m.texcoord_dim;
  for (const auto* src : {&m.vertex_columns, &m.face_columns}) {
    auto& dst = src == &m.vertex_columns ? h.vertex_columns : h.face_columns;
    for (const Column& c : *src) {
      Column e;
      e.name = c.name;
      e.type = c.type;
      e.is_list = c.is_list;
      e.count_type = c.count_type;
      if (e.is_list) e.offsets = {0};
      dst.push_back(std::move(e));
    }
  }
  h.names = m.names;
  h.polylines = m.polylines;
  h.material_libraries = m.material_libraries;
  return h;
}

bool same_schema(const std::vector<Column>& a, const std::vector<Column>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].name != b[i].name || a[i].type != b[i].type || a[i].is_list != b[i].is_list ||
        a[i].count_type != b[i].count_type)
      return false;
  return true;
}

std::vector<uint32_t> parent_to_child(const std::vector<Run>& runs, size_t parent_count) {
  std::vector<uint32_t> map(parent_count, kNone);
  uint32_t c = 0;
  for (const Run& r : runs) {
    if (!r.added)
      for (uint32_t i = 0; i < r.length && size_t(r.parent_start) + i < parent_count; ++i)
        if (map[r.parent_start + i] == kNone) map[r.parent_start + i] = c + i;
    c += r.length;
  }
  return map;
}

namespace {

// Appends records [first, first+count) of a column.
void copy_values(Column& dst, const Column& src, size_t first, size_t count) {
  if (!src.is_list) {
    dst.values.insert(dst.values.end(), src.values.begin() + first, src.values.begin() + first + count);
    return;
  }
  uint32_t base = uint32_t(dst.values.size()) - src.offsets[first];
  dst.values.insert(dst.values.end(), src.values.begin() + src.offsets[first],
                    src.values.begin() + src.offsets[first + count]);
  for (size_t i = first + 1; i <= first + count; ++i) dst.offsets.push_back(src.offsets[i] + base);
}

uint32_t through(const std::vector<uint32_t>* map, uint32_t i) {
  if (!map || i == kNone) return i;
  return i < map->size() ? (*map)[i] : kNone;
}

}  // namespace

void append_faces(Mesh& dst, const Mesh& src, uint32_t first, uint32_t count, const FaceMaps& maps, uint8_t fields) {
  if (count == 0) return;
  uint32_t c0 = src.face_offsets[first], c1 = src.face_offsets[first + count];
  uint32_t shift = uint32_t(dst.corner_vertices.size()) - c0;
  for (uint32_t f = first + 1; f <= first + count; ++f) dst.face_offsets.push_back(src.face_offsets[f] + shift);
  size_t at = dst.corner_vertices.size();
  dst.corner_vertices.resize(at + (c1 - c0));
  for (uint32_t c = c0; c < c1; ++c) {
    uint32_t v = through(maps.vertices, src.corner_vertices[c]);
    if (v == kNone && !maps.keep_dropped) throw CorruptObject("mesh delta: copies a face whose vertex was not kept");
    dst.corner_vertices[at + (c - c0)] = v;
  }
  auto taken = [&](uint8_t bit, const std::vector<uint32_t>& s) { return !s.empty() && (maps.source_fields & bit); };
  auto corners = [&](uint8_t bit, std::vector<uint32_t>& d, const std::vector<uint32_t>& s,
                     const std::vector<uint32_t>* map) {
    if (!(fields & bit)) return;
    if (!taken(bit, s)) {
      d.insert(d.end(), c1 - c0, kNone);
      return;
    }
    for (uint32_t c = c0; c < c1; ++c) d.push_back(through(map, s[c]));
  };
  corners(MeshRecordCodec::kCornerTexcoords, dst.corner_texcoords, src.corner_texcoords, maps.texcoords);
  corners(MeshRecordCodec::kCornerNormals, dst.corner_normals, src.corner_normals, maps.normals);
  for (size_t k = 0; k < dst.face_columns.size(); ++k) copy_values(dst.face_columns[k], src.face_columns[k], first, count);
  auto state = [&](uint8_t bit, std::vector<uint32_t>& d, const std::vector<uint32_t>& s, bool names) {
    if (!(fields & bit)) return;
    if (!taken(bit, s)) {
      d.insert(d.end(), count, names ? kNone : 0);
      return;
    }
    for (uint32_t f = first; f < first + count; ++f) d.push_back(names ? through(maps.names, s[f]) : s[f]);
  };
  state(MeshRecordCodec::kObjects, dst.face_objects, src.face_objects, true);
  state(MeshRecordCodec::kGroups, dst.face_groups, src.face_groups, true);
  state(MeshRecordCodec::kMaterials, dst.face_materials, src.face_materials, true);
  state(MeshRecordCodec::kSmoothing, dst.face_smoothing, src.face_smoothing, false);
}

void append_vertices(Mesh& dst, const Mesh& src, size_t first, size_t count) {
  dst.positions.insert(dst.positions.end(), src.positions.begin() + 3 * first,
                       src.positions.begin() + 3 * (first + count));
  for (size_t k = 0; k < dst.vertex_columns.size(); ++k)
    copy_values(dst.vertex_columns[k], src.vertex_columns[k], first, count);
}

}  // namespace mvcs::objects
