#include "core/PlyWriter.h"

#include <algorithm>
#include <stdexcept>

#include "core/FloatBits.h"
#include "core/ObjFormat.h"
#include "core/TextScanner.h"

namespace mvcs::core::ply {
namespace {

[[noreturn]] void unwritable(const std::string& what) { throw std::invalid_argument("cannot write as PLY: " + what); }

// The layout's properties, if they name exactly the given columns in order (with x, y,
// z or the index list in between); empty otherwise.
std::vector<Field> fields_from_layout(const std::vector<PlyProperty>& props, const std::vector<Column>& cols,
                                      bool vertex) {
  std::vector<Field> fields;
  size_t next = 0;
  int special = 0;
  for (const PlyProperty& p : props) {
    Field f{p, Role::Column};
    if (vertex && (p.name == "x" || p.name == "y" || p.name == "z") && !p.is_list) {
      f.role = Role(p.name[0] - 'x');
      ++special;
    } else if (!vertex && (p.name == "vertex_indices" || p.name == "vertex_index") && p.is_list && is_integer(p.type)) {
      f.role = Role::Indices;
      ++special;
    } else {
      if (next == cols.size() || cols[next].name != p.name || cols[next].is_list != p.is_list) return {};
      f.column = &cols[next++];
      f.decl.type = f.column->type;
      f.decl.count_type = f.column->count_type;
    }
    fields.push_back(std::move(f));
  }
  if (next != cols.size() || special != (vertex ? 3 : 1)) return {};
  return fields;
}

std::vector<Field> default_fields(const Mesh& m, bool vertex) {
  std::vector<Field> fields;
  if (vertex) {
    ScalarType t = m.positions_are_float32 ? ScalarType::Float32 : ScalarType::Float64;
    for (const char* n : {"x", "y", "z"})
      fields.push_back({PlyProperty{n, t, false, ScalarType::UInt8}, Role(n[0] - 'x')});
  } else {
    uint32_t longest = 0;
    for (size_t f = 0; f < m.face_count(); ++f) longest = std::max(longest, m.face_size(f));
    ScalarType count = longest <= 255 ? ScalarType::UInt8 : longest <= 65535 ? ScalarType::UInt16 : ScalarType::UInt32;
    ScalarType index = m.vertex_count() <= 2147483647u ? ScalarType::Int32 : ScalarType::UInt32;
    fields.push_back({PlyProperty{"vertex_indices", index, true, count}, Role::Indices});
  }
  for (const Column& c : vertex ? m.vertex_columns : m.face_columns)
    fields.push_back({PlyProperty{c.name, c.type, c.is_list, c.count_type}, Role::Column, &c});
  return fields;
}

// A value converted to an integer type: rounded toward zero and clamped, NaN as 0.
int64_t to_integer(double v, ScalarType t) {
  if (!(v == v)) return 0;
  return int64_t(std::clamp(v, type_min(t), type_max(t)));
}

void check_columns(const std::vector<Column>& cols, size_t count) {
  for (const Column& c : cols) {
    bool ok = c.is_list ? c.offsets.size() == count + 1 && c.offsets[0] == 0 && c.offsets.back() == c.values.size()
                        : c.values.size() == count;
    if (!ok) unwritable("column '" + c.name + "' does not have one entry per element");
  }
}

}  // namespace

std::vector<int64_t> Strips::flatten() const {
  std::vector<int64_t> out{int64_t(count_type), int64_t(index_type), int64_t(row_lengths.size())};
  out.insert(out.end(), row_lengths.begin(), row_lengths.end());
  out.insert(out.end(), values.begin(), values.end());
  return out;
}

Strips Strips::unflatten(const std::vector<int64_t>& flat) {
  Strips s;
  if (flat.size() < 3) return s;
  s.count_type = ScalarType(std::clamp<int64_t>(flat[0], 0, 7));
  s.index_type = ScalarType(std::clamp<int64_t>(flat[1], 0, 7));
  size_t rows = size_t(std::clamp<int64_t>(flat[2], 0, int64_t(flat.size() - 3)));
  s.row_lengths.assign(flat.begin() + 3, flat.begin() + 3 + rows);
  s.values.assign(flat.begin() + 3 + rows, flat.end());
  return s;
}

PlyWriter::PlyWriter(const Mesh& m)
    : m_(m), ascii_(m.encoding == Encoding::Ascii), big_(m.encoding == Encoding::BinaryBigEndian) {
  if (const char* what = obj_only_data(m_)) unwritable(std::string("PLY cannot store ") + what);
  if (m_.positions.size() % 3) unwritable("positions are not triples");
  if (m_.face_offsets.empty() || m_.face_offsets[0] != 0 || m_.face_offsets.back() != m_.corner_count())
    unwritable("face_offsets do not match the corners");
  for (uint32_t v : m_.corner_vertices)
    if (v >= m_.vertex_count()) unwritable("corner vertex out of range");
  check_columns(m_.vertex_columns, m_.vertex_count());
  check_columns(m_.face_columns, m_.face_count());
  has_vertex_ = !m_.ply.vertex_properties.empty() || m_.vertex_count() || !m_.vertex_columns.empty();
  has_face_ = !m_.ply.face_properties.empty() || m_.face_count() || !m_.face_columns.empty();
  if (has_vertex_) {
    vertex_fields_ = fields_from_layout(m_.ply.vertex_properties, m_.vertex_columns, true);
    if (vertex_fields_.empty()) vertex_fields_ = default_fields(m_, true);
  }
  if (has_face_) {
    face_fields_ = fields_from_layout(m_.ply.face_properties, m_.face_columns, false);
    if (face_fields_.empty()) face_fields_ = default_fields(m_, false);
  }
  vertex_first_ = m_.ply.vertex_first || !has_vertex_ || !has_face_;
}

std::string PlyWriter::write() {
  OutputBuffer out(m_.positions.size() * 6 + m_.corner_count() * 6 + 1024);
  header(out);
  for (int pass = 0; pass < 2; ++pass) {
    bool vertex = (pass == 0) == vertex_first_;
    if (vertex && has_vertex_) {
      for (size_t v = 0; v < m_.vertex_count(); ++v) row(out, true, v, nullptr, 0, "\n");
    } else if (!vertex && has_face_) {
      for (size_t f = 0; f < m_.face_count(); ++f) row(out, false, f, nullptr, 0, "\n");
    }
  }
  return out.take();
}

void PlyWriter::header(OutputBuffer& out) const {
  out.put("ply\nformat ");
  out.put(ascii_ ? "ascii" : big_ ? "binary_big_endian" : "binary_little_endian");
  out.put(" 1.0\n");
  for (const std::string& c : m_.comments) {
    bool obj_info = c.starts_with("obj_info") && (c.size() == 8 || TextScanner::is_blank(c[8]));
    out.put(obj_info ? "" : "comment ");
    out.put(c);
    out.put('\n');
  }
  for (int pass = 0; pass < 2; ++pass) {
    bool vertex = (pass == 0) == vertex_first_;
    if (vertex ? has_vertex_ : has_face_)
      declare(out, vertex ? "vertex" : "face", vertex ? m_.vertex_count() : m_.face_count(),
              vertex ? vertex_fields_ : face_fields_);
  }
  out.put("end_header\n");
}

void PlyWriter::declare(OutputBuffer& out, std::string_view element, size_t count,
                        const std::vector<Field>& fields) const {
  out.put("element ");
  out.put(element);
  out.put(' ');
  out.put_uint(count);
  out.put('\n');
  for (const Field& f : fields) {
    out.put("property ");
    if (f.decl.is_list) {
      out.put("list ");
      out.put(type_name(f.decl.count_type));
      out.put(' ');
    }
    out.put(type_name(f.decl.type));
    out.put(' ');
    out.put(f.decl.name);
    out.put('\n');
  }
}

void PlyWriter::value(OutputBuffer& out, ScalarType t, double v, const layout::NumberStyle* style) const {
  if (ascii_) {
    if (is_integer(t)) out.put_int(to_integer(v, t));
    else if (style && style->kind != layout::NumberStyle::Kind::Shortest)
      out.put_number(v, *style, t == ScalarType::Float32);
    else if (t == ScalarType::Float32) out.put_float(narrow(v));
    else out.put_double(v);
    return;
  }
  switch (t) {
    case ScalarType::Int8: return out.put_scalar(int8_t(to_integer(v, t)), big_);
    case ScalarType::UInt8: return out.put_scalar(uint8_t(to_integer(v, t)), big_);
    case ScalarType::Int16: return out.put_scalar(int16_t(to_integer(v, t)), big_);
    case ScalarType::UInt16: return out.put_scalar(uint16_t(to_integer(v, t)), big_);
    case ScalarType::Int32: return out.put_scalar(int32_t(to_integer(v, t)), big_);
    case ScalarType::UInt32: return out.put_scalar(uint32_t(to_integer(v, t)), big_);
    case ScalarType::Float32: return out.put_scalar(narrow(v), big_);
    case ScalarType::Float64: return out.put_scalar(v, big_);
  }
}

void PlyWriter::count(OutputBuffer& out, ScalarType t, size_t n, const std::string& what) const {
  if (double(n) > type_max(t)) unwritable("a list in '" + what + "' is longer than its count type allows");
  value(out, t, double(n), nullptr);
}

void PlyWriter::row(OutputBuffer& out, bool vertex, size_t i, const layout::NumberStyle* styles, size_t nstyles,
                    std::string_view eol) const {
  const std::vector<Field>& fields = vertex ? vertex_fields_ : face_fields_;
  for (size_t k = 0; k < fields.size(); ++k) {
    const Field& f = fields[k];
    const layout::NumberStyle* st = k < nstyles ? &styles[k] : nullptr;
    if (ascii_ && k) out.put(' ');
    switch (f.role) {
      case Role::X:
      case Role::Y:
      case Role::Z: value(out, f.decl.type, m_.positions[3 * i + size_t(f.role)], st); break;
      case Role::Indices: {
        uint32_t b = m_.face_offsets[i], e = m_.face_offsets[i + 1];
        count(out, f.decl.count_type, e - b, f.decl.name);
        for (uint32_t c = b; c < e; ++c) {
          if (ascii_) out.put(' ');
          value(out, f.decl.type, m_.corner_vertices[c], nullptr);
        }
        break;
      }
      case Role::Column: {
        const Column& c = *f.column;
        if (!c.is_list) {
          value(out, c.type, c.values[i], st);
          break;
        }
        uint32_t b = c.offsets[i], e = c.offsets[i + 1];
        count(out, c.count_type, e - b, c.name);
        for (uint32_t v = b; v < e; ++v) {
          if (ascii_) out.put(' ');
          value(out, c.type, c.values[v], st);
        }
        break;
      }
    }
  }
  if (ascii_) out.put(eol);
}

void PlyWriter::strip_row(OutputBuffer& out, const Strips& strips, size_t row, size_t first_value,
                          std::string_view eol) const {
  const uint64_t n = row < strips.row_lengths.size() ? strips.row_lengths[row] : 0;
  value(out, strips.count_type, double(n), nullptr);
  for (uint64_t k = 0; k < n && first_value + k < strips.values.size(); ++k) {
    if (ascii_) out.put(' ');
    value(out, strips.index_type, double(strips.values[first_value + k]), nullptr);
  }
  if (ascii_) out.put(eol);
}

}  // namespace mvcs::core::ply
