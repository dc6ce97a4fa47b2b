#include "objects/MeshRecordCodec.h"

#include <cmath>

#include "core/FloatBits.h"

namespace mvcs::objects {
using core::Column;
using core::kNone;
using core::Mesh;
using core::ScalarType;

namespace {

// Limits that keep a hostile object from sizing absurd allocations before its bytes run out.
constexpr uint64_t kMaxNames = 1u << 24;
constexpr uint64_t kMaxTable = uint64_t(1) << 31;

constexpr uint8_t kCornerTexcoords = MeshRecordCodec::kCornerTexcoords;
constexpr uint8_t kCornerNormals = MeshRecordCodec::kCornerNormals;
constexpr uint8_t kObjects = MeshRecordCodec::kObjects;
constexpr uint8_t kGroups = MeshRecordCodec::kGroups;
constexpr uint8_t kMaterials = MeshRecordCodec::kMaterials;
constexpr uint8_t kSmoothing = MeshRecordCodec::kSmoothing;

void write_value(ByteWriter& w, ScalarType t, double v) {
  switch (t) {
    case ScalarType::Float32: w.f32(core::narrow(v)); break;
    case ScalarType::Float64: w.decimal(v); break;
    default: w.svarint(int64_t(v)); break;
  }
}

double read_value(ByteReader& r, ScalarType t) {
  switch (t) {
    case ScalarType::Float32: return core::widen(r.f32());
    case ScalarType::Float64: return r.decimal();
    default: return double(r.svarint());
  }
}

ScalarType read_type(ByteReader& r) {
  uint8_t t = r.u8();
  if (t > uint8_t(ScalarType::Float64)) r.fail("bad scalar type " + std::to_string(t));
  return ScalarType(t);
}

void write_strings(ByteWriter& w, const std::vector<std::string>& v) {
  w.varint(v.size());
  for (const auto& s : v) w.str(s);
}

std::vector<std::string> read_strings(ByteReader& r) {
  std::vector<std::string> v(r.count(std::min<uint64_t>(kMaxNames, r.remaining())));
  for (auto& s : v) s = r.str();
  return v;
}

void write_properties(ByteWriter& w, const std::vector<core::PlyProperty>& props) {
  w.varint(props.size());
  for (const auto& p : props) {
    w.str(p.name);
    w.u8(uint8_t(p.type));
    w.u8(p.is_list);
    w.u8(uint8_t(p.count_type));
  }
}

std::vector<core::PlyProperty> read_properties(ByteReader& r) {
  std::vector<core::PlyProperty> props(r.count(std::min<uint64_t>(kMaxNames, r.remaining())));
  for (auto& p : props) {
    p.name = r.str();
    p.type = read_type(r);
    p.is_list = r.u8() != 0;
    p.count_type = read_type(r);
  }
  return props;
}

void write_schema(ByteWriter& w, const std::vector<Column>& cols) {
  w.varint(cols.size());
  for (const auto& c : cols) {
    w.str(c.name);
    w.u8(uint8_t(c.type));
    w.u8(c.is_list);
    w.u8(uint8_t(c.count_type));
  }
}

std::vector<Column> read_schema(ByteReader& r) {
  std::vector<Column> cols(r.count(std::min<uint64_t>(kMaxNames, r.remaining())));
  for (auto& c : cols) {
    c.name = r.str();
    c.type = read_type(r);
    c.is_list = r.u8() != 0;
    c.count_type = read_type(r);
    if (c.is_list) c.offsets = {0};
  }
  return cols;
}

// An optional index (kNone allowed) as varint(idx + 1), 0 meaning none.
void write_opt(ByteWriter& w, uint32_t i) { w.varint(i == kNone ? 0 : uint64_t(i) + 1); }
uint32_t read_opt(ByteReader& r) {
  uint64_t v = r.varint();
  if (v > 0xFFFFFFFFull) r.fail("index out of range");
  return v == 0 ? kNone : uint32_t(v - 1);
}

// A delta-coded optional index: 0 for none, else zigzag(i - prev) + 1.
void write_opt_delta(ByteWriter& w, uint32_t i, int64_t& prev) {
  if (i == kNone) { w.varint(0); return; }
  int64_t d = int64_t(i) - prev;
  w.varint((uint64_t(d << 1) ^ uint64_t(d >> 63)) + 1);
  prev = i;
}
uint32_t read_opt_delta(ByteReader& r, int64_t& prev) {
  uint64_t v = r.varint();
  if (v == 0) return kNone;
  uint64_t z = v - 1;
  int64_t i = prev + (int64_t(z >> 1) ^ -int64_t(z & 1));
  if (i < 0 || i >= int64_t(kNone)) r.fail("index out of range");
  prev = i;
  return uint32_t(i);
}

template <class F>
void for_each_index(std::span<const uint32_t> which, size_t all, F&& f) {
  if (which.empty()) {
    for (size_t i = 0; i < all; ++i) f(uint32_t(i));
  } else {
    for (uint32_t i : which) f(i);
  }
}

void write_columns(ByteWriter& w, const std::vector<Column>& cols,
                   std::span<const uint32_t> which, size_t all) {
  for (const auto& c : cols) {
    if (!c.is_list) {
      for_each_index(which, all, [&](uint32_t i) { write_value(w, c.type, c.values[i]); });
      continue;
    }
    for_each_index(which, all, [&](uint32_t i) { w.varint(c.offsets[i + 1] - c.offsets[i]); });
    for_each_index(which, all, [&](uint32_t i) {
      for (uint32_t k = c.offsets[i]; k < c.offsets[i + 1]; ++k) write_value(w, c.type, c.values[k]);
    });
  }
}

void read_columns(ByteReader& r, std::vector<Column>& cols, size_t n) {
  for (auto& c : cols) {
    if (!c.is_list) {
      c.values.reserve(c.values.size() + std::min<size_t>(n, r.remaining()));
      for (size_t i = 0; i < n; ++i) c.values.push_back(read_value(r, c.type));
      continue;
    }
    size_t first = c.offsets.size() - 1;
    for (size_t i = 0; i < n; ++i) {
      uint64_t len = r.count(r.remaining());
      c.offsets.push_back(uint32_t(c.offsets.back() + len));
    }
    for (size_t k = c.offsets[first]; k < c.offsets.back(); ++k) c.values.push_back(read_value(r, c.type));
  }
}

}  // namespace

void MeshRecordCodec::write_header(ByteWriter& w, const Mesh& m) {
  w.u8(uint8_t(m.format));
  w.u8(uint8_t(m.encoding));
  w.u8(m.positions_are_float32);
  w.u8(m.texcoord_dim);
  w.str(m.off_keyword);
  w.str(m.header);
  write_strings(w, m.comments);
  write_strings(w, m.material_libraries);
  write_strings(w, m.names);
  w.u8(m.ply.vertex_first);
  write_properties(w, m.ply.vertex_properties);
  write_properties(w, m.ply.face_properties);
  write_schema(w, m.vertex_columns);
  write_schema(w, m.face_columns);
  w.u8(fields_of(m));
  w.varint(m.polylines.size());
  for (const auto& l : m.polylines) {
    w.varint(l.vertices.size());
    int64_t prev = 0;
    for (uint32_t v : l.vertices) write_opt_delta(w, v, prev);
    w.u8(!l.texcoords.empty());
    prev = 0;
    for (uint32_t t : l.texcoords) write_opt_delta(w, t, prev);
    write_opt(w, l.object);
    write_opt(w, l.group);
    write_opt(w, l.material);
  }
  w.varint(m.vertex_count());
  w.varint(m.texcoord_count());
  w.varint(m.normal_count());
  w.varint(m.face_count());
  w.varint(m.corner_count());
}

TableCounts MeshRecordCodec::read_header(ByteReader& r, Mesh& m) {
  m = Mesh{};
  uint8_t format = r.u8(), encoding = r.u8();
  if (format > 3) r.fail("bad mesh format " + std::to_string(format));
  if (encoding > 2) r.fail("bad mesh encoding " + std::to_string(encoding));
  m.format = core::MeshFormat(format);
  m.encoding = core::Encoding(encoding);
  m.positions_are_float32 = r.u8() != 0;
  m.texcoord_dim = r.u8();
  if (m.texcoord_dim < 1 || m.texcoord_dim > 3) r.fail("bad texcoord dimension");
  m.off_keyword = r.str();
  m.header = r.str();
  m.comments = read_strings(r);
  m.material_libraries = read_strings(r);
  m.names = read_strings(r);
  m.ply.vertex_first = r.u8() != 0;
  m.ply.vertex_properties = read_properties(r);
  m.ply.face_properties = read_properties(r);
  m.vertex_columns = read_schema(r);
  m.face_columns = read_schema(r);
  uint8_t flags = r.u8();
  m.polylines.resize(r.count(std::min<uint64_t>(kMaxTable, r.remaining())));
  for (auto& l : m.polylines) {
    l.vertices.resize(r.count(r.remaining()));
    int64_t prev = 0;
    for (auto& v : l.vertices) {
      v = read_opt_delta(r, prev);
      if (v == kNone) r.fail("polyline without vertex");
    }
    if (r.u8()) {
      l.texcoords.resize(l.vertices.size());
      prev = 0;
      for (auto& t : l.texcoords) t = read_opt_delta(r, prev);
    }
    l.object = read_opt(r);
    l.group = read_opt(r);
    l.material = read_opt(r);
  }
  TableCounts c;
  c.vertices = r.count(kMaxTable);
  c.texcoords = r.count(kMaxTable);
  c.normals = r.count(kMaxTable);
  c.faces = r.count(kMaxTable);
  c.corners = r.count(kMaxTable);
  c.flags = flags;
  m.positions.reserve(std::min<uint64_t>(c.vertices, r.remaining()) * 3);
  m.face_offsets.reserve(std::min<uint64_t>(c.faces, r.remaining()) + 1);
  m.corner_vertices.reserve(std::min<uint64_t>(c.corners, r.remaining()));
  return c;
}

uint8_t MeshRecordCodec::fields_of(const Mesh& m) {
  return uint8_t((m.corner_texcoords.empty() ? 0 : kCornerTexcoords) |
                 (m.corner_normals.empty() ? 0 : kCornerNormals) |
                 (m.face_objects.empty() ? 0 : kObjects) | (m.face_groups.empty() ? 0 : kGroups) |
                 (m.face_materials.empty() ? 0 : kMaterials) |
                 (m.face_smoothing.empty() ? 0 : kSmoothing));
}

namespace {

// A pool of `dim`-component values, one component at a time, each a delta stream: a
// component of neighbouring records shares its exponent and leading digits.
void write_pool(ByteWriter& w, const std::vector<double>& values, size_t dim, bool float32,
                std::span<const uint32_t> which, size_t all) {
  for (size_t k = 0; k < dim; ++k) {
    DecimalStream ds;
    uint32_t bits = 0;
    for_each_index(which, all, [&](uint32_t i) {
      double x = values[size_t(i) * dim + k];
      if (float32) w.f32_delta(core::narrow(x), bits);
      else w.decimal_delta(x, ds);
    });
  }
}

void read_pool(ByteReader& r, std::vector<double>& values, size_t dim, bool float32, size_t n) {
  size_t first = values.size();
  values.resize(first + n * dim);
  for (size_t k = 0; k < dim; ++k) {
    DecimalStream ds;
    uint32_t bits = 0;
    for (size_t i = 0; i < n; ++i)
      values[first + i * dim + k] = float32 ? core::widen(r.f32_delta(bits)) : r.decimal_delta(ds);
  }
}

}  // namespace

void MeshRecordCodec::write_positions(ByteWriter& w, const Mesh& m, std::span<const uint32_t> which) {
  write_pool(w, m.positions, 3, m.positions_are_float32, which, m.vertex_count());
}

void MeshRecordCodec::write_vertices(ByteWriter& w, const Mesh& m, std::span<const uint32_t> which, bool positions) {
  if (positions) write_positions(w, m, which);
  write_columns(w, m.vertex_columns, which, m.vertex_count());
}

void MeshRecordCodec::read_vertices(ByteReader& r, Mesh& m, size_t n, bool positions) {
  if (n > r.remaining()) r.fail("vertex count exceeds the bytes");
  if (positions) read_pool(r, m.positions, 3, m.positions_are_float32, n);
  else m.positions.resize(m.positions.size() + 3 * n);
  read_columns(r, m.vertex_columns, n);
}

void MeshRecordCodec::write_texcoords(ByteWriter& w, const Mesh& m, std::span<const uint32_t> which) {
  write_pool(w, m.texcoords, m.texcoord_dim, false, which, m.texcoord_count());
}

void MeshRecordCodec::read_texcoords(ByteReader& r, Mesh& m, size_t n) {
  if (n > r.remaining()) r.fail("texcoord count exceeds the bytes");
  read_pool(r, m.texcoords, m.texcoord_dim, false, n);
}

void MeshRecordCodec::write_normals(ByteWriter& w, const Mesh& m, std::span<const uint32_t> which) {
  write_pool(w, m.normals, 3, false, which, m.normal_count());
}

void MeshRecordCodec::read_normals(ByteReader& r, Mesh& m, size_t n) {
  if (n > r.remaining()) r.fail("normal count exceeds the bytes");
  read_pool(r, m.normals, 3, false, n);
}

void MeshRecordCodec::write_faces(ByteWriter& w, const Mesh& m, std::span<const uint32_t> which, uint8_t fields,
                                  CornerCoding coding) {
  size_t all = m.face_count();
  for_each_index(which, all, [&](uint32_t f) { w.varint(m.face_size(f)); });
  if (which.empty()) {
    write_corner_vertices(w, m.corner_vertices, coding);
  } else {
    std::vector<uint32_t> corners;
    for (uint32_t f : which)
      corners.insert(corners.end(), m.corner_vertices.begin() + m.face_offsets[f],
                     m.corner_vertices.begin() + m.face_offsets[f + 1]);
    write_corner_vertices(w, corners, coding);
  }
  auto corner_field = [&](uint8_t bit, const std::vector<uint32_t>& idx) {
    if (!(fields & bit)) return;
    int64_t p = 0;
    for_each_index(which, all, [&](uint32_t f) {
      for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c)
        write_opt_delta(w, idx.empty() ? kNone : idx[c], p);
    });
  };
  corner_field(kCornerTexcoords, m.corner_texcoords);
  corner_field(kCornerNormals, m.corner_normals);
  write_columns(w, m.face_columns, which, all);
  auto face_field = [&](uint8_t bit, const std::vector<uint32_t>& v, bool optional) {
    if (!(fields & bit)) return;
    for_each_index(which, all, [&](uint32_t f) {
      uint32_t x = v.empty() ? (optional ? kNone : 0) : v[f];
      if (optional) write_opt(w, x); else w.varint(x);
    });
  };
  face_field(kObjects, m.face_objects, true);
  face_field(kGroups, m.face_groups, true);
  face_field(kMaterials, m.face_materials, true);
  face_field(kSmoothing, m.face_smoothing, false);
}

void MeshRecordCodec::read_faces(ByteReader& r, Mesh& m, size_t n, const TableCounts& layout, CornerCoding coding) {
  if (n > r.remaining()) r.fail("face count exceeds the bytes");
  size_t first_corner = m.corner_vertices.size();
  m.face_offsets.reserve(m.face_offsets.size() + n);
  for (size_t i = 0; i < n; ++i) {
    uint64_t size = r.varint();
    if (size > layout.corners || m.face_offsets.back() + size > layout.corners)
      r.fail("face corner count exceeds the header's corner count");
    m.face_offsets.push_back(uint32_t(m.face_offsets.back() + size));
  }
  size_t corners = m.face_offsets.back() - first_corner;
  if (corners > r.remaining()) r.fail("corner count exceeds the bytes");
  read_corner_vertices(r, corners, coding, m.corner_vertices);
  auto corner_field = [&](uint8_t bit, std::vector<uint32_t>& idx) {
    if (!(layout.flags & bit)) return;
    int64_t p = 0;
    idx.reserve(idx.size() + corners);
    for (size_t c = 0; c < corners; ++c) idx.push_back(read_opt_delta(r, p));
  };
  corner_field(kCornerTexcoords, m.corner_texcoords);
  corner_field(kCornerNormals, m.corner_normals);
  read_columns(r, m.face_columns, n);
  auto face_field = [&](uint8_t bit, std::vector<uint32_t>& v, bool optional) {
    if (!(layout.flags & bit)) return;
    for (size_t i = 0; i < n; ++i) {
      if (optional) { v.push_back(read_opt(r)); continue; }
      uint64_t x = r.varint();
      if (x > 0xFFFFFFFFull) r.fail("smoothing group out of range");
      v.push_back(uint32_t(x));
    }
  };
  face_field(kObjects, m.face_objects, true);
  face_field(kGroups, m.face_groups, true);
  face_field(kMaterials, m.face_materials, true);
  face_field(kSmoothing, m.face_smoothing, false);
}

}  // namespace mvcs::objects
