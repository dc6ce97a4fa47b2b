#include "core/PlyFormat.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/ByteOrder.h"
#include "core/FloatBits.h"
#include "core/ObjFormat.h"
#include "core/OutputBuffer.h"
#include "core/TextScanner.h"

namespace mvcs::core {
namespace {

struct TypeName {
  std::string_view name;
  ScalarType type;
};
// The first spelling of each type is the one written.
constexpr TypeName kTypeNames[] = {
    {"char", ScalarType::Int8},      {"uchar", ScalarType::UInt8},    {"short", ScalarType::Int16},
    {"ushort", ScalarType::UInt16},  {"int", ScalarType::Int32},      {"uint", ScalarType::UInt32},
    {"float", ScalarType::Float32},  {"double", ScalarType::Float64}, {"int8", ScalarType::Int8},
    {"uint8", ScalarType::UInt8},    {"int16", ScalarType::Int16},    {"uint16", ScalarType::UInt16},
    {"int32", ScalarType::Int32},    {"uint32", ScalarType::UInt32},  {"float32", ScalarType::Float32},
    {"float64", ScalarType::Float64}};

bool parse_type(std::string_view s, ScalarType& t) {
  for (const TypeName& n : kTypeNames)
    if (n.name == s) return t = n.type, true;
  return false;
}

std::string_view type_name(ScalarType t) {
  for (const TypeName& n : kTypeNames)
    if (n.type == t) return n.name;
  return "?";
}

size_t type_size(ScalarType t) {
  static constexpr size_t kSize[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return kSize[size_t(t)];
}

bool is_integer(ScalarType t) { return t != ScalarType::Float32 && t != ScalarType::Float64; }

double type_min(ScalarType t) {
  static constexpr double kMin[] = {-128.0, 0.0, -32768.0, 0.0, -2147483648.0, 0.0, 0.0, 0.0};
  return kMin[size_t(t)];
}

double type_max(ScalarType t) {
  static constexpr double kMax[] = {127.0, 255.0, 32767.0, 65535.0, 2147483647.0, 4294967295.0, 0.0, 0.0};
  return kMax[size_t(t)];
}

enum class Role : uint8_t { X, Y, Z, Indices, Column };

// Room for `extra` more elements, growing geometrically so that many small requests
// stay linear overall.
template <class T>
void reserve_more(std::vector<T>& v, size_t extra) {
  if (v.capacity() - v.size() < extra) v.reserve(std::max(v.size() + extra, 2 * v.capacity()));
}

struct Element {
  enum Kind { Vertex, Face, Tristrips } kind;
  uint64_t count = 0;
  size_t line = 0;
  std::vector<PlyProperty> props;
  std::vector<Role> roles;
  std::vector<size_t> columns;  // per property: its column index, for Role::Column
};

// Values of binary data, bounds-checked; errors carry the byte offset.
class BinarySource {
 public:
  BinarySource(std::string_view data, size_t base, bool big, const std::string& name)
      : begin_(data.data()), p_(data.data()), end_(data.data() + data.size()), base_(base), big_(big), name_(name) {}

  double value(ScalarType t) {
    switch (t) {
      case ScalarType::Int8: return get<int8_t>();
      case ScalarType::UInt8: return get<uint8_t>();
      case ScalarType::Int16: return get<int16_t>();
      case ScalarType::UInt16: return get<uint16_t>();
      case ScalarType::Int32: return get<int32_t>();
      case ScalarType::UInt32: return get<uint32_t>();
      case ScalarType::Float32: return widen(get<float>());
      case ScalarType::Float64: return get<double>();
    }
    return 0;
  }
  int64_t integer(ScalarType t, const char*) {
    switch (t) {
      case ScalarType::Int8: return get<int8_t>();
      case ScalarType::UInt8: return get<uint8_t>();
      case ScalarType::Int16: return get<int16_t>();
      case ScalarType::UInt16: return get<uint16_t>();
      case ScalarType::Int32: return get<int32_t>();
      case ScalarType::UInt32: return get<uint32_t>();
      default: return 0;  // the header only allows integer types here
    }
  }
  // Refuses a list of n values before anything is reserved for it.
  void need(int64_t n, ScalarType t) {
    if (uint64_t(n) > uint64_t(end_ - p_) / type_size(t))
      fail("a list of " + std::to_string(n) + " values runs past the end of the file");
  }
  // Trailing bytes other than line ends or blanks would be silently lost.
  void finish() {
    for (const char* q = p_; q != end_; ++q)
      if (*q != '\n' && *q != '\r' && *q != ' ' && *q != '\t')
        fail(std::to_string(end_ - p_) + " bytes of unexpected data after the last element");
  }
  [[noreturn]] void fail(const std::string& message) const {
    throw ParseError(name_, 0, message + " (at byte offset " + std::to_string(base_ + size_t(p_ - begin_)) + ")");
  }

 private:
  template <class T>
  T get() {
    if (size_t(end_ - p_) < sizeof(T)) fail("the file ends inside the data");
    T v = load<T>(p_, big_);
    p_ += sizeof(T);
    return v;
  }
  const char* begin_;
  const char* p_;
  const char* end_;
  size_t base_;
  bool big_;
  const std::string& name_;
};

// Values of ASCII data: whitespace-separated tokens, lines not significant.
class AsciiSource {
 public:
  explicit AsciiSource(TextScanner& sc) : sc_(sc) {}

  double value(ScalarType t) {
    std::string_view tok = sc_.expect_token("a property value");
    // A float property holds the float nearest to its text, as binary32 would, so that
    // its values are exactly floats whatever the encoding.
    if (t == ScalarType::Float32) return widen(sc_.to_float(tok));
    double v = sc_.to_double(tok);
    if (is_integer(t)) {
      if (!(v == std::trunc(v) && v >= type_min(t) && v <= type_max(t)))
        sc_.fail("value " + TextScanner::quote(tok) + " is not a " + std::string(type_name(t)));
      v += 0.0;  // "-0" in an integer property is 0
    }
    return v;
  }
  int64_t integer(ScalarType t, const char*) { return int64_t(value(t)); }
  void need(int64_t n, ScalarType) {
    if (uint64_t(n) > (sc_.rest().size() + 1) / 2)
      fail("a list of " + std::to_string(n) + " values is longer than the rest of the file");
  }
  void finish() {
    std::string_view extra;
    if (sc_.next_token(extra)) fail("unexpected data after the last element: " + TextScanner::quote(extra));
  }
  [[noreturn]] void fail(const std::string& message) const { sc_.fail(message); }

 private:
  TextScanner& sc_;
};

class PlyReader {
 public:
  PlyReader(std::string_view bytes, const std::string& name, const ReadOptions& options)
      : bytes_(bytes), name_(name), sc_(bytes, name), options_(options) {}

  Mesh run() {
    m_.format = MeshFormat::Ply;
    header();
    layout();
    if (m_.encoding == Encoding::Ascii) {
      sc_.reject_nul();
      AsciiSource src(sc_);
      data(src);
    } else {
      size_t start = sc_.offset();
      BinarySource src(bytes_.substr(start), start, m_.encoding == Encoding::BinaryBigEndian, name_);
      data(src);
    }
    return std::move(m_);
  }

 private:
  static void split(std::string_view line, std::vector<std::string_view>& out) {
    out.clear();
    size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && TextScanner::is_blank(line[i])) ++i;
      size_t s = i;
      while (i < line.size() && !TextScanner::is_blank(line[i])) ++i;
      if (i > s) out.push_back(line.substr(s, i - s));
    }
  }

  void header() {
    std::string_view line;
    std::vector<std::string_view> t;
    if (!sc_.next_line(line) || (split(line, t), t.size() != 1 || t[0] != "ply"))
      sc_.fail("not a PLY file: the first line must be 'ply'");
    bool have_format = false;
    for (;;) {
      if (!sc_.next_line(line)) sc_.fail("the PLY header has no 'end_header'");
      split(line, t);
      if (t.empty()) continue;
      std::string_view key = t[0];
      if (key == "end_header") {
        if (t.size() != 1) sc_.fail("unexpected text after 'end_header'");
        break;
      }
      if (key == "comment") {
        size_t at = size_t(t[0].data() - line.data()) + 7;
        if (at < line.size()) ++at;  // the blank after the keyword
        m_.comments.emplace_back(line.substr(at));
      } else if (key == "obj_info") {
        m_.comments.emplace_back(line.substr(size_t(t[0].data() - line.data())));
      } else if (key == "format") {
        if (have_format || t.size() != 3) sc_.fail("expected one 'format <encoding> <version>' line");
        if (t[1] == "ascii") m_.encoding = Encoding::Ascii;
        else if (t[1] == "binary_little_endian") m_.encoding = Encoding::BinaryLittleEndian;
        else if (t[1] == "binary_big_endian") m_.encoding = Encoding::BinaryBigEndian;
        else sc_.fail("unknown PLY format " + TextScanner::quote(t[1]));
        have_format = true;
      } else if (key == "element") {
        if (t.size() != 3) sc_.fail("expected 'element <name> <count>'");
        Element el;
        if (t[1] == "vertex") el.kind = Element::Vertex;
        else if (t[1] == "face") el.kind = Element::Face;
        else if (t[1] == "tristrips") el.kind = Element::Tristrips;
        else sc_.fail("unsupported PLY element " + TextScanner::quote(t[1]));
        for (const Element& e : elements_)
          if (e.kind == el.kind || (e.kind != Element::Vertex && el.kind != Element::Vertex))
            sc_.fail("a second '" + std::string(t[1]) +
                     "' element (only one vertex and one face or tristrips element are supported)");
        el.count = sc_.to_uint(t[2], options_.max_elements, "element count");
        el.line = sc_.line();
        elements_.push_back(std::move(el));
      } else if (key == "property") {
        if (elements_.empty()) sc_.fail("a property before any element");
        PlyProperty p;
        bool ok;
        if (t.size() >= 2 && t[1] == "list") {
          ok = t.size() == 5 && parse_type(t[2], p.count_type) && parse_type(t[3], p.type);
          if (ok && !is_integer(p.count_type)) sc_.fail("a list count must have an integer type");
          p.is_list = true;
        } else {
          ok = t.size() == 3 && parse_type(t[1], p.type);
        }
        if (!ok) sc_.fail("expected 'property <type> <name>' or 'property list <type> <type> <name>' with known types");
        p.name = std::string(t.back());
        for (const PlyProperty& q : elements_.back().props)
          if (q.name == p.name) sc_.fail("duplicate property " + TextScanner::quote(p.name));
        elements_.back().props.push_back(std::move(p));
      } else {
        sc_.fail("unknown PLY header line starting with " + TextScanner::quote(key));
      }
    }
    if (!have_format) sc_.fail("the PLY header has no 'format' line");
  }

  // Assigns roles and columns, checks the required properties and that the counts fit
  // in the remaining bytes, then sizes the mesh.
  void layout() {
    uint64_t need = 0;  // bytes (binary) or tokens (ASCII) the data needs at least
    for (Element& el : elements_) {
      uint64_t row = 0;
      bool xyz[3] = {false, false, false};
      bool indices = false;
      for (const PlyProperty& p : el.props) {
        row += m_.encoding == Encoding::Ascii ? 1 : type_size(p.is_list ? p.count_type : p.type);
        Role role = Role::Column;
        if (el.kind == Element::Vertex && (p.name == "x" || p.name == "y" || p.name == "z")) {
          if (p.is_list) fail_at(el.line, "property " + p.name + " must be a scalar");
          role = Role(p.name[0] - 'x');
          xyz[p.name[0] - 'x'] = true;
        } else if (el.kind != Element::Vertex && (p.name == "vertex_indices" || p.name == "vertex_index")) {
          if (!p.is_list || !is_integer(p.type)) fail_at(el.line, "property " + p.name + " must be a list of integers");
          if (indices) fail_at(el.line, "a face element with both vertex_indices and vertex_index");
          role = Role::Indices;
          indices = true;
        } else if (el.kind == Element::Tristrips) {
          fail_at(el.line, "a tristrips element may only have the list vertex_indices, not " + p.name);
        }
        el.roles.push_back(role);
        std::vector<Column>& cols = el.kind == Element::Vertex ? m_.vertex_columns : m_.face_columns;
        el.columns.push_back(cols.size());
        if (role == Role::Column) {
          Column c;
          c.name = p.name;
          c.type = p.type;
          c.is_list = p.is_list;
          c.count_type = p.count_type;
          if (c.is_list) c.offsets.push_back(0);
          cols.push_back(std::move(c));
        }
      }
      if (el.kind == Element::Vertex && !(xyz[0] && xyz[1] && xyz[2]))
        fail_at(el.line, "the vertex element needs properties x, y and z");
      if (el.kind != Element::Vertex && !indices)
        fail_at(el.line, "the face element needs a list property vertex_indices");
      if (row && el.count > (UINT64_MAX / 4 - need) / row) fail_at(el.line, "element counts are too large");
      need += el.count * row;
      if (el.kind == Element::Vertex) {
        nv_ = el.count;
        m_.ply.vertex_properties = el.props;
        m_.positions_are_float32 = true;
        for (const PlyProperty& p : el.props)
          if (p.name == "x" || p.name == "y" || p.name == "z")
            m_.positions_are_float32 &= p.type == ScalarType::Float32;
      } else {
        m_.ply.vertex_first = elements_.front().kind == Element::Vertex;
        if (el.kind == Element::Face) {
          m_.ply.face_properties = el.props;
        } else {
          PlyProperty p;
          p.name = "vertex_indices";
          p.type = ScalarType::Int32;
          p.is_list = true;
          p.count_type = ScalarType::UInt8;
          m_.ply.face_properties = {p};
        }
      }
    }
    const uint64_t remaining = bytes_.size() - sc_.offset();
    if (m_.encoding == Encoding::Ascii ? need * 2 > remaining + 1 : need > remaining)
      fail_at(elements_.empty() ? 0 : elements_.back().line,
              "the header declares more elements than the remaining " + std::to_string(remaining) + " bytes can hold");
    m_.positions.resize(3 * nv_);
    for (Column& c : m_.vertex_columns) c.values.reserve(nv_);
    for (const Element& el : elements_) {
      if (el.kind == Element::Face) {
        m_.face_offsets.reserve(el.count + 1);
        m_.corner_vertices.reserve(std::min<uint64_t>(3 * el.count, remaining));
        for (Column& c : m_.face_columns) c.values.reserve(c.is_list ? 0 : el.count);
      }
    }
  }

  [[noreturn]] void fail_at(size_t line, const std::string& message) const { sc_.fail_at(line, message); }

  template <class Source>
  void data(Source& src) {
    for (const Element& el : elements_) {
      if (el.kind == Element::Vertex) vertices(src, el);
      else if (el.kind == Element::Face) faces(src, el);
      else tristrips(src, el);
    }
    src.finish();
  }

  template <class Source>
  int64_t list_count(Source& src, const PlyProperty& p) {
    int64_t n = src.integer(p.count_type, "list count");
    if (n < 0) src.fail("negative list count " + std::to_string(n));
    src.need(n, p.type);
    return n;
  }

  template <class Source>
  void column_value(Source& src, const PlyProperty& p, Column& c) {
    if (!p.is_list) {
      c.values.push_back(src.value(p.type));
      return;
    }
    int64_t n = list_count(src, p);
    if (c.values.size() + uint64_t(n) > options_.max_elements) src.fail("too many list values in " + c.name);
    for (int64_t i = 0; i < n; ++i) c.values.push_back(src.value(p.type));
    c.offsets.push_back(uint32_t(c.values.size()));
  }

  template <class Source>
  uint32_t index(Source& src, ScalarType t) {
    int64_t i = src.integer(t, "vertex index");
    if (i < 0 || uint64_t(i) >= nv_)
      src.fail("vertex index " + std::to_string(i) + " is out of range (" + std::to_string(nv_) + " vertices)");
    return uint32_t(i);
  }

  template <class Source>
  void vertices(Source& src, const Element& el) {
    double* pos = m_.positions.data();
    const size_t np = el.props.size();
    for (uint64_t v = 0; v < el.count; ++v, pos += 3) {
      for (size_t k = 0; k < np; ++k) {
        const PlyProperty& p = el.props[k];
        Role r = el.roles[k];
        if (r == Role::Column) column_value(src, p, m_.vertex_columns[el.columns[k]]);
        else pos[size_t(r)] = src.value(p.type);
      }
    }
  }

  template <class Source>
  void faces(Source& src, const Element& el) {
    const size_t np = el.props.size();
    for (uint64_t f = 0; f < el.count; ++f) {
      for (size_t k = 0; k < np; ++k) {
        const PlyProperty& p = el.props[k];
        if (el.roles[k] == Role::Column) {
          column_value(src, p, m_.face_columns[el.columns[k]]);
          continue;
        }
        int64_t n = list_count(src, p);
        if (m_.corner_vertices.size() + uint64_t(n) > options_.max_elements) src.fail("too many face corners");
        for (int64_t i = 0; i < n; ++i) m_.corner_vertices.push_back(index(src, p.type));
        m_.face_offsets.push_back(uint32_t(m_.corner_vertices.size()));
      }
    }
  }

  // Strip s gives triangle i as (s[i], s[i+1], s[i+2]) for even i and (s[i+1], s[i],
  // s[i+2]) for odd i; triangles repeating a vertex only stitch strips together.
  template <class Source>
  void tristrips(Source& src, const Element& el) {
    const PlyProperty& p = el.props[0];
    std::vector<uint32_t> strip;
    auto flush = [&] {
      for (size_t i = 0; i + 2 < strip.size(); ++i) {
        uint32_t a = strip[i], b = strip[i + 1], c = strip[i + 2];
        if (i % 2) std::swap(a, b);
        if (a == b || b == c || a == c) continue;
        if (m_.corner_vertices.size() + 3 > options_.max_elements) src.fail("too many face corners");
        m_.corner_vertices.insert(m_.corner_vertices.end(), {a, b, c});
        m_.face_offsets.push_back(uint32_t(m_.corner_vertices.size()));
      }
      strip.clear();
    };
    for (uint64_t s = 0; s < el.count; ++s) {
      int64_t n = list_count(src, p);  // bounded by the bytes left, so safe to reserve for
      reserve_more(m_.corner_vertices, 3 * size_t(n));
      reserve_more(m_.face_offsets, size_t(n));
      for (int64_t i = 0; i < n; ++i) {
        int64_t v = src.integer(p.type, "vertex index");
        if (v == -1 || (p.type == ScalarType::UInt32 && v == 0xFFFFFFFF)) {
          flush();
          continue;
        }
        if (v < 0 || uint64_t(v) >= nv_)
          src.fail("vertex index " + std::to_string(v) + " is out of range (" + std::to_string(nv_) + " vertices)");
        strip.push_back(uint32_t(v));
      }
      flush();
    }
  }

  std::string_view bytes_;
  const std::string& name_;
  TextScanner sc_;
  const ReadOptions& options_;
  Mesh m_;
  std::vector<Element> elements_;
  uint64_t nv_ = 0;
};

// --- writing --------------------------------------------------------------------------

[[noreturn]] void unwritable(const std::string& what) { throw std::invalid_argument("cannot write as PLY: " + what); }

// One property as written: where its values come from.
struct Field {
  PlyProperty decl;
  Role role;
  const Column* column = nullptr;
};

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

class PlyWriter {
 public:
  explicit PlyWriter(const Mesh& m)
      : m_(m),
        out_(m.positions.size() * 6 + m.corner_count() * 6 + 1024),
        ascii_(m.encoding == Encoding::Ascii),
        big_(m.encoding == Encoding::BinaryBigEndian) {}

  std::string run() {
    if (const char* what = obj_only_data(m_)) unwritable(std::string("PLY cannot store ") + what);
    if (m_.positions.size() % 3) unwritable("positions are not triples");
    if (m_.face_offsets.empty() || m_.face_offsets[0] != 0 || m_.face_offsets.back() != m_.corner_count())
      unwritable("face_offsets do not match the corners");
    for (uint32_t v : m_.corner_vertices)
      if (v >= m_.vertex_count()) unwritable("corner vertex out of range");
    check_columns(m_.vertex_columns, m_.vertex_count());
    check_columns(m_.face_columns, m_.face_count());

    bool has_vertex = !m_.ply.vertex_properties.empty() || m_.vertex_count() || !m_.vertex_columns.empty();
    bool has_face = !m_.ply.face_properties.empty() || m_.face_count() || !m_.face_columns.empty();
    std::vector<Field> vf, ff;
    if (has_vertex) {
      vf = fields_from_layout(m_.ply.vertex_properties, m_.vertex_columns, true);
      if (vf.empty()) vf = default_fields(m_, true);
    }
    if (has_face) {
      ff = fields_from_layout(m_.ply.face_properties, m_.face_columns, false);
      if (ff.empty()) ff = default_fields(m_, false);
    }

    out_.put("ply\nformat ");
    out_.put(ascii_ ? "ascii" : big_ ? "binary_big_endian" : "binary_little_endian");
    out_.put(" 1.0\n");
    for (const std::string& c : m_.comments) {
      bool obj_info = c.starts_with("obj_info") && (c.size() == 8 || TextScanner::is_blank(c[8]));
      out_.put(obj_info ? "" : "comment ");
      out_.put(c);
      out_.put('\n');
    }
    bool vertex_first = m_.ply.vertex_first || !has_vertex || !has_face;
    for (int pass = 0; pass < 2; ++pass) {
      bool vertex = (pass == 0) == vertex_first;
      if (vertex ? has_vertex : has_face)
        declare(vertex ? "vertex" : "face", vertex ? m_.vertex_count() : m_.face_count(), vertex ? vf : ff);
    }
    out_.put("end_header\n");
    for (int pass = 0; pass < 2; ++pass) {
      bool vertex = (pass == 0) == vertex_first;
      if (vertex && has_vertex) {
        for (size_t v = 0; v < m_.vertex_count(); ++v) row(vf, v);
      } else if (!vertex && has_face) {
        for (size_t f = 0; f < m_.face_count(); ++f) row(ff, f);
      }
    }
    return out_.take();
  }

 private:
  static void check_columns(const std::vector<Column>& cols, size_t count) {
    for (const Column& c : cols) {
      bool ok = c.is_list ? c.offsets.size() == count + 1 && c.offsets[0] == 0 && c.offsets.back() == c.values.size()
                          : c.values.size() == count;
      if (!ok) unwritable("column '" + c.name + "' does not have one entry per element");
    }
  }

  void declare(std::string_view element, size_t count, const std::vector<Field>& fields) {
    out_.put("element ");
    out_.put(element);
    out_.put(' ');
    out_.put_uint(count);
    out_.put('\n');
    for (const Field& f : fields) {
      out_.put("property ");
      if (f.decl.is_list) {
        out_.put("list ");
        out_.put(type_name(f.decl.count_type));
        out_.put(' ');
      }
      out_.put(type_name(f.decl.type));
      out_.put(' ');
      out_.put(f.decl.name);
      out_.put('\n');
    }
  }

  void value(ScalarType t, double v) {
    if (ascii_) {
      if (is_integer(t)) out_.put_int(to_integer(v, t));
      else if (t == ScalarType::Float32) out_.put_float(narrow(v));
      else out_.put_double(v);
      return;
    }
    switch (t) {
      case ScalarType::Int8: return out_.put_scalar(int8_t(to_integer(v, t)), big_);
      case ScalarType::UInt8: return out_.put_scalar(uint8_t(to_integer(v, t)), big_);
      case ScalarType::Int16: return out_.put_scalar(int16_t(to_integer(v, t)), big_);
      case ScalarType::UInt16: return out_.put_scalar(uint16_t(to_integer(v, t)), big_);
      case ScalarType::Int32: return out_.put_scalar(int32_t(to_integer(v, t)), big_);
      case ScalarType::UInt32: return out_.put_scalar(uint32_t(to_integer(v, t)), big_);
      case ScalarType::Float32: return out_.put_scalar(narrow(v), big_);
      case ScalarType::Float64: return out_.put_scalar(v, big_);
    }
  }

  void count(ScalarType t, size_t n, const std::string& what) {
    if (double(n) > type_max(t)) unwritable("a list in '" + what + "' is longer than its count type allows");
    value(t, double(n));
  }

  void row(const std::vector<Field>& fields, size_t i) {
    bool first = true;
    for (const Field& f : fields) {
      if (ascii_ && !first) out_.put(' ');
      first = false;
      switch (f.role) {
        case Role::X:
        case Role::Y:
        case Role::Z: value(f.decl.type, m_.positions[3 * i + size_t(f.role)]); break;
        case Role::Indices: {
          uint32_t b = m_.face_offsets[i], e = m_.face_offsets[i + 1];
          count(f.decl.count_type, e - b, f.decl.name);
          for (uint32_t c = b; c < e; ++c) {
            if (ascii_) out_.put(' ');
            value(f.decl.type, m_.corner_vertices[c]);
          }
          break;
        }
        case Role::Column: {
          const Column& c = *f.column;
          if (!c.is_list) {
            value(c.type, c.values[i]);
            break;
          }
          uint32_t b = c.offsets[i], e = c.offsets[i + 1];
          count(c.count_type, e - b, c.name);
          for (uint32_t k = b; k < e; ++k) {
            if (ascii_) out_.put(' ');
            value(c.type, c.values[k]);
          }
          break;
        }
      }
    }
    if (ascii_) out_.put('\n');
  }

  const Mesh& m_;
  OutputBuffer out_;
  bool ascii_, big_;
};

}  // namespace

Mesh read_ply(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  return PlyReader(bytes, name, options).run();
}

std::string write_ply(const Mesh& mesh) { return PlyWriter(mesh).run(); }

}  // namespace mvcs::core
