#include "core/OffFormat.h"

#include <stdexcept>

#include "core/ObjFormat.h"
#include "core/OutputBuffer.h"
#include "core/TextScanner.h"

namespace mvcs::core {
namespace {

struct OffLayout {
  bool st = false, color = false, normal = false, four = false;
};

bool parse_keyword(std::string_view w, OffLayout& k) {
  if (w.size() < 3 || w.substr(w.size() - 3) != "OFF") return false;
  w.remove_suffix(3);
  while (!w.empty()) {
    bool* flag;
    size_t len = 1;
    if (w.substr(0, 2) == "ST") flag = &k.st, len = 2;
    else if (w[0] == 'C') flag = &k.color;
    else if (w[0] == 'N') flag = &k.normal;
    else if (w[0] == '4') flag = &k.four;
    else return false;
    if (*flag) return false;
    *flag = true;
    w.remove_prefix(len);
  }
  return true;
}

// The vertex Columns a layout implies, in vertex-line order; `colors` is 3 or 4.
std::vector<std::string> column_names(const OffLayout& k, size_t colors) {
  std::vector<std::string> names;
  if (k.four) names.push_back("w");
  if (k.normal) names.insert(names.end(), {"nx", "ny", "nz"});
  if (k.color) names.insert(names.end(), {"r", "g", "b"});
  if (k.color && colors == 4) names.push_back("a");
  if (k.st) names.insert(names.end(), {"s", "t"});
  return names;
}

class OffReader {
 public:
  OffReader(std::string_view bytes, const std::string& name, const ReadOptions& options)
      : sc_(bytes, name), options_(options) {}

  Mesh run() {
    sc_.reject_nul();
    sc_.set_comment_sink(&m_.comments);
    m_.format = MeshFormat::Off;
    m_.encoding = Encoding::Ascii;
    header();
    vertices();
    faces();
    std::string_view extra;
    if (sc_.next_token(extra)) sc_.fail("unexpected data after the last face: " + TextScanner::quote(extra));
    return std::move(m_);
  }

 private:
  void header() {
    std::string_view kw = sc_.expect_token("the OFF keyword");
    if (!parse_keyword(kw, layout_)) {
      if (kw.size() > 3 && kw.substr(kw.size() - 4) == "nOFF")
        sc_.fail("nOFF (vertices of a declared dimension) is not supported");
      sc_.fail("not an OFF file: expected a keyword such as OFF, COFF, NOFF or CNOFF, found " + TextScanner::quote(kw));
    }
    m_.off_keyword = std::string(kw);
    std::string_view t = sc_.expect_token("the vertex count");
    if (t == "BINARY") sc_.fail("binary OFF is not supported");
    nv_ = sc_.to_uint(t, options_.max_elements, "vertex count");
    nf_ = sc_.to_uint(sc_.expect_token("the face count"), options_.max_elements, "face count");
    uint64_t ne = sc_.to_uint(sc_.expect_token("the edge count"), UINT64_MAX, "edge count");
    if (ne) m_.header = std::to_string(ne);

    // Every value is a token of at least one byte plus a separator.
    uint64_t per_vertex =
        3 + (layout_.four ? 1 : 0) + (layout_.normal ? 3 : 0) + (layout_.color ? 3 : 0) + (layout_.st ? 2 : 0);
    uint64_t tokens = nv_ * per_vertex + nf_;
    if (tokens * 2 > sc_.rest().size() + 1)
      sc_.fail("the header declares " + std::to_string(nv_) + " vertices and " + std::to_string(nf_) +
               " faces, more than the remaining " + std::to_string(sc_.rest().size()) + " bytes can hold");
  }

  double number(const char* what) { return sc_.to_double(sc_.expect_token(what)); }

  void vertices() {
    m_.positions.reserve(3 * nv_);
    size_t colors = 0;
    const size_t extra_first = (layout_.four ? 1 : 0) + (layout_.normal ? 3 : 0);
    for (uint64_t v = 0; v < nv_; ++v) {
      double x = number("a vertex coordinate"), y = number("a vertex coordinate"), z = number("a vertex coordinate");
      m_.positions.insert(m_.positions.end(), {x, y, z});
      double values[16];
      size_t n = 0;
      for (; n < extra_first; ++n) values[n] = number("a vertex value");
      if (layout_.color) {
        // Colours have 3 or 4 components, so they (and s t after them) are the rest of
        // the line.
        std::string_view t;
        size_t rest = 0;
        while (sc_.next_token_on_line(t)) {
          if (n + rest == 16) sc_.fail("too many values on a vertex line");
          values[n + rest++] = sc_.to_double(t);
        }
        size_t c = rest - (layout_.st ? 2 : 0);
        if (rest < (layout_.st ? 2u : 0u) || (c != 3 && c != 4))
          sc_.fail("expected 3 or 4 colour values" + std::string(layout_.st ? " and s t" : "") +
                   " after the vertex coordinates on this line, found " + std::to_string(rest) + " values");
        if (v == 0) colors = c;
        if (c != colors)
          sc_.fail("mixed vertex colours are not supported: the first vertex has " + std::to_string(colors) +
                   " colour components, this one " + std::to_string(c));
        n += rest;
      } else if (layout_.st) {
        values[n++] = number("a texture coordinate");
        values[n++] = number("a texture coordinate");
      }
      if (v == 0) {
        for (const std::string& name : column_names(layout_, colors)) {
          m_.vertex_columns.emplace_back();
          m_.vertex_columns.back().name = name;
          m_.vertex_columns.back().values.reserve(nv_);
        }
      }
      for (size_t i = 0; i < n; ++i) m_.vertex_columns[i].values.push_back(values[i]);
    }
  }

  void faces() {
    m_.face_offsets.reserve(nf_ + 1);
    m_.corner_vertices.reserve(std::min<uint64_t>(3 * nf_, sc_.rest().size() / 2));
    Column* color = nullptr;
    for (uint64_t f = 0; f < nf_; ++f) {
      uint64_t n = sc_.to_uint(sc_.expect_token("a face vertex count"), options_.max_elements, "face vertex count");
      if (m_.corner_vertices.size() + n > options_.max_elements) sc_.fail("too many face corners");
      for (uint64_t i = 0; i < n; ++i) {
        std::string_view t = sc_.expect_token("a face vertex index");
        uint64_t idx = sc_.to_uint(t, UINT32_MAX, "vertex index");
        if (idx >= nv_)
          sc_.fail("vertex index " + std::to_string(idx) + " is out of range (" + std::to_string(nv_) + " vertices)");
        m_.corner_vertices.push_back(uint32_t(idx));
      }
      m_.face_offsets.push_back(uint32_t(m_.corner_vertices.size()));
      std::string_view t;
      while (sc_.next_token_on_line(t)) {
        double value = sc_.to_double(t);
        if (!color) {
          m_.face_columns.emplace_back();
          color = &m_.face_columns.back();
          color->name = "color";
          color->is_list = true;
          color->offsets.assign(f + 1, 0);
        }
        color->values.push_back(value);
      }
      if (color) color->offsets.push_back(uint32_t(color->values.size()));
    }
  }

  TextScanner sc_;
  const ReadOptions& options_;
  Mesh m_;
  OffLayout layout_;
  uint64_t nv_ = 0, nf_ = 0;
};

[[noreturn]] void unwritable(const std::string& what) { throw std::invalid_argument("cannot write as OFF: " + what); }

}  // namespace

bool is_off_keyword(std::string_view word) {
  OffLayout k;
  return parse_keyword(word, k);
}

Mesh read_off(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  return OffReader(bytes, name, options).run();
}

void put_off_vertex(OutputBuffer& out, const Mesh& m, size_t v, const OffStyles& s) {
  out.put_numbers(m.positions.data() + 3 * v, 3, s.positions);
  for (const Column& c : m.vertex_columns) {
    out.put(' ');
    out.put_number(c.values[v], s.columns);
  }
  out.put(s.vertex_suffix);
  out.put(s.eol);
}

void put_off_face(OutputBuffer& out, const Mesh& m, size_t f, const Column* color, const OffStyles& s) {
  out.put_uint(m.face_size(f));
  for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) {
    out.put(' ');
    out.put_uint(m.corner_vertices[c]);
  }
  if (color) {
    for (uint32_t i = color->offsets[f]; i < color->offsets[f + 1]; ++i) {
      out.put(' ');
      out.put_number(color->values[i], s.colors);
    }
  }
  out.put(s.face_suffix);
  out.put(s.eol);
}

const Column* check_off_writable(const Mesh& m) {
  OffLayout k;
  if (!parse_keyword(m.off_keyword, k)) unwritable("bad keyword '" + m.off_keyword + "'");
  if (const char* what = obj_only_data(m)) unwritable(std::string("OFF cannot store ") + what);
  const size_t nv = m.vertex_count(), nf = m.face_count();
  if (m.positions.size() % 3) unwritable("positions are not triples");
  if (m.face_offsets.empty() || m.face_offsets[0] != 0 || m.face_offsets.back() != m.corner_count())
    unwritable("face_offsets do not match the corners");
  bool has_alpha = false;
  for (const Column& c : m.vertex_columns) has_alpha |= c.name == "a";
  std::vector<std::string> expected = column_names(k, has_alpha ? 4 : 3);
  if (nv == 0 && m.vertex_columns.empty()) expected.clear();
  bool ok = m.vertex_columns.size() == expected.size();
  for (size_t i = 0; ok && i < expected.size(); ++i)
    ok = m.vertex_columns[i].name == expected[i] && !m.vertex_columns[i].is_list &&
         m.vertex_columns[i].values.size() == nv;
  if (!ok) unwritable("the vertex columns do not match the keyword " + m.off_keyword);
  const Column* color = nullptr;
  if (!m.face_columns.empty()) {
    color = &m.face_columns[0];
    if (m.face_columns.size() > 1 || color->name != "color" || !color->is_list || color->offsets.size() != nf + 1 ||
        color->offsets.back() != color->values.size())
      unwritable("the only face column OFF can store is the list 'color'");
  }
  for (uint32_t v : m.corner_vertices)
    if (v >= nv) unwritable("corner vertex out of range");

  return color;
}

std::string write_off(const Mesh& m) {
  const Column* color = check_off_writable(m);
  const size_t nv = m.vertex_count(), nf = m.face_count();
  OutputBuffer out(m.positions.size() * 10 + m.corner_count() * 8 + 1024);
  out.put(m.off_keyword);
  out.put('\n');
  for (const std::string& c : m.comments) {
    out.put('#');
    out.put(c);
    out.put('\n');
  }
  out.put_uint(nv);
  out.put(' ');
  out.put_uint(nf);
  out.put(' ');
  bool numeric_header = !m.header.empty() && m.header.find_first_not_of("0123456789") == std::string::npos;
  out.put(numeric_header ? std::string_view(m.header) : std::string_view("0"));
  out.put('\n');
  const OffStyles styles;
  for (size_t v = 0; v < nv; ++v) put_off_vertex(out, m, v, styles);
  for (size_t f = 0; f < nf; ++f) put_off_face(out, m, f, color, styles);
  return out.take();
}

}  // namespace mvcs::core
