#include "core/Mesh.h"

#include <bit>
#include <cstring>

namespace mvcs::core {
namespace {

// Content equality compares doubles by bits: NaN equals itself, -0.0 differs from 0.0.
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

}  // namespace

bool Column::operator==(const Column& o) const {
  return name == o.name && type == o.type && is_list == o.is_list &&
         count_type == o.count_type && same_bits(values, o.values) && offsets == o.offsets;
}

bool Mesh::operator==(const Mesh& o) const {
  return format == o.format && encoding == o.encoding && same_bits(positions, o.positions) &&
         positions_are_float32 == o.positions_are_float32 && vertex_columns == o.vertex_columns &&
         texcoord_dim == o.texcoord_dim && same_bits(texcoords, o.texcoords) &&
         same_bits(normals, o.normals) && face_offsets == o.face_offsets &&
         corner_vertices == o.corner_vertices && corner_texcoords == o.corner_texcoords &&
         corner_normals == o.corner_normals && face_columns == o.face_columns &&
         names == o.names && face_objects == o.face_objects && face_groups == o.face_groups &&
         face_materials == o.face_materials && face_smoothing == o.face_smoothing &&
         polylines == o.polylines && material_libraries == o.material_libraries &&
         comments == o.comments && header == o.header && off_keyword == o.off_keyword &&
         ply == o.ply;
}

void Mesh::take_file_fields(const Mesh& from) {
  format = from.format;
  encoding = from.encoding;
  positions_are_float32 = from.positions_are_float32;
  comments = from.comments;
  header = from.header;
  off_keyword = from.off_keyword;
  ply = from.ply;
}

}  // namespace mvcs::core
