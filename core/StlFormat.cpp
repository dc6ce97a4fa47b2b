#include "core/StlFormat.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>

#include "core/ByteOrder.h"
#include "core/FloatBits.h"
#include "core/ObjFormat.h"
#include "core/OutputBuffer.h"
#include "core/TextScanner.h"

namespace mvcs::core {
namespace {

constexpr size_t kHeaderSize = 80, kTriangleSize = 50;

// Positions with identical bits share one vertex. Open addressing over vertex indices;
// the keys are the positions already in the mesh.
class VertexWelder {
 public:
  VertexWelder(std::vector<double>& positions, size_t expected_vertices) : pos_(positions) {
    size_t cap = 64;
    while (cap < 2 * expected_vertices) cap *= 2;
    table_.assign(cap, kNone);
  }

  uint32_t add(double x, double y, double z) {
    const double key[3] = {x, y, z};
    size_t mask = table_.size() - 1;
    for (size_t h = hash(key) & mask;; h = (h + 1) & mask) {
      uint32_t v = table_[h];
      if (v == kNone) {
        v = uint32_t(pos_.size() / 3);
        pos_.insert(pos_.end(), key, key + 3);
        table_[h] = v;
        if (2 * (size_t(v) + 1) > table_.size()) grow();
        return v;
      }
      if (std::memcmp(&pos_[3 * size_t(v)], key, sizeof key) == 0) return v;
    }
  }

 private:
  static size_t hash(const double* k) {
    uint64_t a = std::bit_cast<uint64_t>(k[0]), b = std::bit_cast<uint64_t>(k[1]), c = std::bit_cast<uint64_t>(k[2]);
    uint64_t h = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull) * 0xC2B2AE3D27D4EB4Full ^
                 (c + 0x8CB92BA72F3D8DD7ull) * 0x165667B19E3779F9ull;
    return size_t(h ^ (h >> 31));
  }

  void grow() {
    std::vector<uint32_t> old(table_.size() * 2, kNone);
    old.swap(table_);
    size_t mask = table_.size() - 1;
    for (uint32_t v : old) {
      if (v == kNone) continue;
      size_t h = hash(&pos_[3 * size_t(v)]) & mask;
      while (table_[h] != kNone) h = (h + 1) & mask;
      table_[h] = v;
    }
  }

  std::vector<double>& pos_;
  std::vector<uint32_t> table_;
};

Column make_column(const char* name, ScalarType type, size_t reserve) {
  Column c;
  c.name = name;
  c.type = type;
  c.values.reserve(reserve);
  return c;
}

uint32_t stated_count(std::string_view bytes) { return load<uint32_t>(bytes.data() + kHeaderSize, false); }

// `head`: the file's first bytes (at least 84 when `size` is); `size`: the whole file's.
std::string size_mismatch(std::string_view head, uint64_t size) {
  if (size < kHeaderSize + 4)
    return "not an STL file: too short for binary STL (" + std::to_string(size) +
           " bytes, at least 84 needed) and it does not start with 'solid'";
  uint64_t n = stated_count(head);
  return "binary STL size mismatch: the count says " + std::to_string(n) +
         " triangles = " + std::to_string(84 + 50 * n) + " bytes, the file has " + std::to_string(size);
}
std::string size_mismatch(std::string_view bytes) { return size_mismatch(bytes, bytes.size()); }

bool is_binary_stl_size(std::string_view head, uint64_t size) {
  return head.size() >= kHeaderSize + 4 && size == kHeaderSize + 4 + kTriangleSize * uint64_t(stated_count(head));
}

// Where the text of an ASCII STL starts: after a BOM and blank lines.
size_t text_start(std::string_view bytes) {
  size_t s = 0;
  if (bytes.substr(0, 3) == "\xEF\xBB\xBF") s = 3;
  while (s < bytes.size() && (TextScanner::is_blank(bytes[s]) || bytes[s] == '\n')) ++s;
  return s;
}

Mesh read_binary(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  const size_t n = stated_count(bytes);
  if (3 * uint64_t(n) > options.max_elements)
    throw ParseError(
        name, 0,
        std::to_string(n) + " triangles exceed the limit of " + std::to_string(options.max_elements) + " corners");
  Mesh m;
  m.format = MeshFormat::Stl;
  m.encoding = Encoding::BinaryLittleEndian;
  m.positions_are_float32 = true;
  m.header.assign(bytes.data(), kHeaderSize);
  m.face_offsets.resize(n + 1);
  m.corner_vertices.resize(3 * n);
  m.positions.reserve(3 * (n / 2 + 16));
  m.face_columns = {make_column("nx", ScalarType::Float32, n), make_column("ny", ScalarType::Float32, n),
                    make_column("nz", ScalarType::Float32, n), make_column("attribute", ScalarType::UInt16, n)};
  VertexWelder welder(m.positions, n / 2 + 16);
  const char* p = bytes.data() + kHeaderSize + 4;
  for (size_t t = 0; t < n; ++t, p += kTriangleSize) {
    for (int k = 0; k < 3; ++k) m.face_columns[k].values.push_back(widen(load<float>(p + 4 * k, false)));
    for (int c = 0; c < 3; ++c) {
      const char* q = p + 12 + 12 * c;
      m.corner_vertices[3 * t + c] =
          welder.add(widen(load<float>(q, false)), widen(load<float>(q + 4, false)), widen(load<float>(q + 8, false)));
    }
    m.face_columns[3].values.push_back(load<uint16_t>(p + 48, false));
    m.face_offsets[t + 1] = uint32_t(3 * (t + 1));
  }
  return m;
}

bool iequals(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) { return (x | 0x20) == y; });
}

Mesh read_ascii(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  TextScanner sc(bytes, name);
  sc.reject_nul();
  Mesh m;
  m.format = MeshFormat::Stl;
  m.encoding = Encoding::Ascii;
  std::string_view tok = sc.expect_token("'solid'");
  if (!iequals(tok, "solid")) sc.fail("not an ASCII STL file: expected 'solid'");
  std::string_view rest;
  if (sc.next_line(rest) && !rest.empty()) rest.remove_prefix(1);  // the blank after 'solid'
  m.header = std::string(rest);
  m.face_columns = {make_column("nx", ScalarType::Float64, 0), make_column("ny", ScalarType::Float64, 0),
                    make_column("nz", ScalarType::Float64, 0)};
  VertexWelder welder(m.positions, bytes.size() / 400);
  auto expect = [&](const char* word) {
    std::string_view t = sc.expect_token(word);
    if (!iequals(t, word)) sc.fail(std::string("expected '") + word + "', found " + TextScanner::quote(t));
  };
  auto number = [&] { return sc.to_double(sc.expect_token("a number")); };
  for (;;) {
    tok = sc.expect_token("'facet' or 'endsolid'");
    if (iequals(tok, "endsolid")) {
      sc.next_line(rest);  // the solid's name again
      if (sc.next_token(tok)) sc.fail("unexpected data after 'endsolid' (only one solid per file is supported)");
      break;
    }
    if (!iequals(tok, "facet")) sc.fail("expected 'facet' or 'endsolid', found " + TextScanner::quote(tok));
    expect("normal");
    for (int k = 0; k < 3; ++k) m.face_columns[k].values.push_back(number());
    expect("outer");
    expect("loop");
    const size_t first = m.corner_vertices.size();
    for (;;) {
      tok = sc.expect_token("'vertex' or 'endloop'");
      if (iequals(tok, "endloop")) break;
      if (!iequals(tok, "vertex")) sc.fail("expected 'vertex' or 'endloop', found " + TextScanner::quote(tok));
      double x = number(), y = number(), z = number();
      if (m.corner_vertices.size() >= options.max_elements) sc.fail("too many facet vertices");
      m.corner_vertices.push_back(welder.add(x, y, z));
    }
    if (m.corner_vertices.size() - first < 3) sc.fail("a facet needs at least 3 vertices");
    expect("endfacet");
    m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
  }
  return m;
}

[[noreturn]] void unwritable(const std::string& what) { throw std::invalid_argument("cannot write as STL: " + what); }

}  // namespace

bool is_binary_stl_size(std::string_view bytes) { return is_binary_stl_size(bytes, bytes.size()); }

void check_stl_head(std::string_view head, uint64_t size, const std::string& name) {
  if (is_binary_stl_size(head, size)) return;
  size_t s = text_start(head);
  if (s == head.size() && head.size() < size) return;  // blank as far as it goes: no verdict yet
  if (!iequals(head.substr(s, 5), "solid")) throw ParseError(name, 0, size_mismatch(head, size));
  if (size < kHeaderSize + 4) return;
  try {
    TextScanner(head, name).reject_nul();
  } catch (const ParseError& e) {
    throw ParseError(name, 0, size_mismatch(head, size) + " (and it is not ASCII STL: " + e.what() + ")");
  }
}

Mesh read_stl(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  if (is_binary_stl_size(bytes)) return read_binary(bytes, name, options);
  size_t s = text_start(bytes);
  if (!iequals(bytes.substr(s, 5), "solid")) throw ParseError(name, 0, size_mismatch(bytes));
  try {
    return read_ascii(bytes, name, options);
  } catch (const ParseError& e) {
    if (bytes.size() >= kHeaderSize + 4 && bytes.find('\0') != std::string_view::npos)
      throw ParseError(name, 0, size_mismatch(bytes) + " (and it is not ASCII STL: " + e.what() + ")");
    throw;
  }
}

void put_stl_facet(OutputBuffer& out, const Mesh& m, size_t f, const StlNormals& n, const StlStyles& s) {
  out.put(s.indents[0]);
  out.put("facet normal ");
  for (int k = 0; k < 3; ++k) {
    if (k) out.put(' ');
    out.put_number(n.column[k] ? n.column[k]->values[f] : 0.0, s.normals);
  }
  out.put(s.eol);
  out.put(s.indents[1]);
  out.put("outer loop");
  out.put(s.eol);
  for (uint32_t c = m.face_offsets[f]; c < m.face_offsets[f + 1]; ++c) {
    out.put(s.indents[2]);
    out.put("vertex ");
    out.put_numbers(m.positions.data() + 3 * size_t(m.corner_vertices[c]), 3, s.positions);
    out.put(s.eol);
  }
  out.put(s.indents[3]);
  out.put("endloop");
  out.put(s.eol);
  out.put(s.indents[4]);
  out.put("endfacet");
  out.put(s.eol);
}

StlNormals stl_normals(const Mesh& m) {
  StlNormals n;
  for (const Column& c : m.face_columns) {
    int k = c.name == "nx" ? 0 : c.name == "ny" ? 1 : c.name == "nz" ? 2 : -1;
    if (k >= 0 && !c.is_list && c.values.size() == m.face_count()) n.column[k] = &c;
  }
  return n;
}

void check_stl_writable(const Mesh& m) {
  if (const char* what = obj_only_data(m)) unwritable(std::string("STL cannot store ") + what);
  if (!m.vertex_columns.empty()) unwritable("STL has no vertex columns ('" + m.vertex_columns[0].name + "')");
  if (m.positions.size() % 3) unwritable("positions are not triples");
  const size_t nf = m.face_count(), nv = m.vertex_count();
  if (m.face_offsets.empty() || m.face_offsets[0] != 0 || m.face_offsets.back() != m.corner_count())
    unwritable("face_offsets do not match the corners");
  for (uint32_t v : m.corner_vertices)
    if (v >= nv) unwritable("corner vertex out of range");
  const bool binary = m.encoding != Encoding::Ascii;
  for (const Column& c : m.face_columns) {
    int k = c.name == "nx" ? 0 : c.name == "ny" ? 1 : c.name == "nz" ? 2 : c.name == "attribute" && binary ? 3 : -1;
    if (k < 0 || c.is_list || c.values.size() != nf) unwritable("STL cannot store face column '" + c.name + "'");
  }
  if (!binary)
    for (size_t f = 0; f < nf; ++f)
      if (m.face_size(f) < 3) unwritable("an STL facet needs at least 3 vertices");
}

std::string write_stl(const Mesh& m) {
  check_stl_writable(m);
  const size_t nf = m.face_count();
  const bool binary = m.encoding != Encoding::Ascii;
  const Column* col[4] = {nullptr, nullptr, nullptr, nullptr};  // nx ny nz attribute
  for (const Column& c : m.face_columns) {
    int k = c.name == "nx" ? 0 : c.name == "ny" ? 1 : c.name == "nz" ? 2 : c.name == "attribute" && binary ? 3 : -1;
    if (k >= 0) col[k] = &c;
  }
  auto value = [&](int k, size_t f) { return col[k] ? col[k]->values[f] : 0.0; };
  const StlNormals normals{col[0], col[1], col[2]};
  const double* pos = m.positions.data();

  if (binary) {
    if (nf > UINT32_MAX) unwritable("too many triangles");
    for (size_t f = 0; f < nf; ++f)
      if (m.face_size(f) != 3)
        unwritable("binary STL stores only triangles, face " + std::to_string(f) + " has " +
                   std::to_string(m.face_size(f)) + " corners");
    OutputBuffer out(kHeaderSize + 4 + kTriangleSize * nf);
    char header[kHeaderSize] = {};
    std::memcpy(header, m.header.data(), std::min(m.header.size(), kHeaderSize));
    out.put_bytes(header, kHeaderSize);
    out.put_scalar(uint32_t(nf), false);
    for (size_t f = 0; f < nf; ++f) {
      for (int k = 0; k < 3; ++k) out.put_scalar(narrow(value(k, f)), false);
      for (uint32_t c = 3 * uint32_t(f); c < 3 * f + 3; ++c)
        for (int k = 0; k < 3; ++k) out.put_scalar(narrow(pos[3 * size_t(m.corner_vertices[c]) + k]), false);
      double a = value(3, f);
      out.put_scalar(uint16_t(a == a ? std::clamp(a, 0.0, 65535.0) : 0.0), false);
    }
    return out.take();
  }

  // The name is the rest of one line.
  std::string_view name(m.header);
  name = name.substr(0, std::min(name.find('\n'), name.find('\0')));
  while (!name.empty() && name.back() == '\r') name.remove_suffix(1);
  OutputBuffer out(m.corner_count() * 60 + nf * 80 + 64);
  out.put("solid ");
  out.put(name);
  out.put('\n');
  const StlStyles styles;
  for (size_t f = 0; f < nf; ++f) put_stl_facet(out, m, f, normals, styles);
  out.put("endsolid ");
  out.put(name);
  out.put('\n');
  return out.take();
}

}  // namespace mvcs::core
