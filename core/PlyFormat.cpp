#include "core/PlyFormat.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/ByteOrder.h"
#include "core/FloatBits.h"
#include "core/ObjFormat.h"
#include "core/PlyTypes.h"
#include "core/PlyWriter.h"
#include "core/TextScanner.h"

namespace mvcs::core {
namespace {
using namespace ply;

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
    if (strips) {
      strips->count_type = p.count_type;
      strips->index_type = p.type;
    }
    for (uint64_t s = 0; s < el.count; ++s) {
      int64_t n = list_count(src, p);  // bounded by the bytes left, so safe to reserve for
      if (strips) strips->row_lengths.push_back(uint64_t(n));
      reserve_more(m_.corner_vertices, 3 * size_t(n));
      reserve_more(m_.face_offsets, size_t(n));
      for (int64_t i = 0; i < n; ++i) {
        int64_t v = src.integer(p.type, "vertex index");
        if (strips) strips->values.push_back(v);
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


 public:
  ply::Strips* strips = nullptr;  // when set, receives the tristrips as the file has them

 private:
  std::string_view bytes_;
  const std::string& name_;
  TextScanner sc_;
  const ReadOptions& options_;
  Mesh m_;
  std::vector<Element> elements_;
  uint64_t nv_ = 0;
};

}  // namespace

Mesh read_ply(std::string_view bytes, const std::string& name, const ReadOptions& options, ply::Strips* strips) {
  PlyReader r(bytes, name, options);
  r.strips = strips;
  return r.run();
}

std::string write_ply(const Mesh& mesh) { return ply::PlyWriter(mesh).write(); }

}  // namespace mvcs::core
