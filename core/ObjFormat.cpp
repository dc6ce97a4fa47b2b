#include "core/ObjFormat.h"

#include <stdexcept>
#include <unordered_map>

#include "core/ObjRecords.h"
#include "core/OutputBuffer.h"
#include "core/TextScanner.h"

namespace mvcs::core {
namespace {

bool is_blank(char c) { return TextScanner::is_blank(c); }

// The vertex component counts OBJ allows and the Columns the extra components become.
const std::vector<std::string>& vertex_column_names(size_t components) {
  static const std::vector<std::string> none, w{"w"}, rgb{"r", "g", "b"}, rgba{"r", "g", "b", "a"};
  switch (components) {
    case 4: return w;
    case 6: return rgb;
    case 7: return rgba;
    default: return none;
  }
}

// An index as written: nonzero, possibly negative (relative). Bounded to 12 digits, which
// is far beyond any uint32 index, so the value cannot overflow.
bool parse_index(const char*& p, const char* e, int64_t& value) {
  bool negative = false;
  if (p != e && (*p == '-' || *p == '+')) negative = *p++ == '-';
  const char* s = p;
  uint64_t v = 0;
  while (p != e && static_cast<unsigned char>(*p - '0') < 10) {
    v = v * 10 + uint64_t(*p - '0');
    if (++p - s > 12) return false;
  }
  if (p == s) return false;
  value = negative ? -int64_t(v) : int64_t(v);
  return true;
}

// The largest positive index seen for one pool, and where: positive indices may refer
// forward, so they are checked once the file's element counts are known.
struct IndexUse {
  int64_t max = 0;
  size_t line = 0;
};

// o, g and usemtl: which name is current (as a raw id over all names ever stated) and,
// once a face uses it, its index in Mesh::names.
struct NameState {
  bool seen = false;
  uint32_t raw = kNone;
  uint32_t used = kNone;
};

class ObjReader {
 public:
  ObjReader(std::string_view bytes, const std::string& name, const ReadOptions& options)
      : sc_(bytes, name), options_(options) {}

  Mesh run() {
    sc_.reject_nul();
    m_.format = MeshFormat::Obj;
    m_.encoding = Encoding::Ascii;
    std::string_view line;
    while (sc_.next_line(line)) {
      const char* p = line.data();
      const char* e = p + line.size();
      while (p != e && is_blank(*p)) ++p;
      if (p == e) continue;
      // A comment line never continues, so a comment ending in a backslash stays one line.
      if (*p != '#' && e[-1] == '\\') {
        std::string_view joined = sc_.join_continued(std::string_view(p, size_t(e - p)));
        p = joined.data();
        e = p + joined.size();
        while (p != e && is_blank(*p)) ++p;
        if (p == e) continue;
      }
      if (*p == '#') {
        m_.comments.emplace_back(p + 1, e);
        continue;
      }
      const char* k = p;
      while (p != e && !is_blank(*p)) ++p;
      statement(std::string_view(k, size_t(p - k)), p, e);
    }
    finish();
    return std::move(m_);
  }

 private:
  void statement(std::string_view key, const char* p, const char* e) {
    if (key.size() == 1) {
      switch (key[0]) {
        case 'v': return vertex(p, e);
        case 'f': return face(p, e);
        case 'l': return polyline(p, e);
        case 'o': return name_statement(object_, m_.face_objects, p, e);
        case 'g': return name_statement(group_, m_.face_groups, p, e);
        case 's': return smoothing(p, e);
      }
    } else if (key == "vt") {
      return texcoord(p, e);
    } else if (key == "vn") {
      return normal(p, e);
    } else if (key == "usemtl") {
      return name_statement(material_, m_.face_materials, p, e);
    } else if (key == "mtllib") {
      return mtllib(p, e);
    }
    sc_.fail("unsupported OBJ statement " + TextScanner::quote(key));
  }

  // An inline comment: '#' after a blank runs to the end of the (joined) line.
  void comment(const char* p, const char* e) { m_.comments.emplace_back(p + 1, e); }

  // Reads up to `max` numbers from the rest of the statement into `out`.
  size_t numbers(const char* p, const char* e, double* out, size_t max, const char* what) {
    size_t n = 0;
    for (;;) {
      while (p != e && is_blank(*p)) ++p;
      if (p == e) break;
      if (*p == '#') {
        comment(p, e);
        break;
      }
      if (n == max)
        sc_.fail(std::string("too many components for '") + what + "' (at most " + std::to_string(max) + ")");
      const char* q = TextScanner::parse_double(p, e, out[n]);
      if (!q || (q != e && !is_blank(*q))) {
        const char* t = p;
        while (t != e && !is_blank(*t)) ++t;
        sc_.to_double(std::string_view(p, size_t(t - p)));  // throws with the precise reason
        sc_.fail("bad number");
      }
      ++n;
      p = q;
    }
    return n;
  }

  void vertex(const char* p, const char* e) {
    double c[7];
    size_t n = numbers(p, e, c, 7, "v");
    if (n != 3 && n != 4 && n != 6 && n != 7)
      sc_.fail("a vertex has x y z, x y z w, x y z r g b or x y z r g b a; this one has " + std::to_string(n) +
               " components");
    if (vertex_components_ != n) {
      if (vertex_components_ != 0)
        sc_.fail("mixed vertex components are not supported: earlier vertices have " +
                 std::to_string(vertex_components_) + " components, this one has " + std::to_string(n));
      vertex_components_ = n;
      for (const std::string& name : vertex_column_names(n)) {
        m_.vertex_columns.emplace_back();
        m_.vertex_columns.back().name = name;
      }
    }
    m_.positions.push_back(c[0]);
    m_.positions.push_back(c[1]);
    m_.positions.push_back(c[2]);
    for (size_t i = 3; i < n; ++i) m_.vertex_columns[i - 3].values.push_back(c[i]);
    ++vertex_count_;
  }

  void texcoord(const char* p, const char* e) {
    double c[3];
    size_t n = numbers(p, e, c, 3, "vt");
    if (n == 0) sc_.fail("a texture coordinate needs 1 to 3 components");
    if (texcoord_count_ == 0) {
      m_.texcoord_dim = uint8_t(n);
    } else if (n != m_.texcoord_dim) {
      sc_.fail("mixed texture coordinate dimensions are not supported: earlier 'vt' have " +
               std::to_string(m_.texcoord_dim) + " components, this one has " + std::to_string(n));
    }
    m_.texcoords.insert(m_.texcoords.end(), c, c + n);
    ++texcoord_count_;
  }

  void normal(const char* p, const char* e) {
    double c[3];
    if (numbers(p, e, c, 3, "vn") != 3) sc_.fail("a normal needs 3 components");
    m_.normals.insert(m_.normals.end(), c, c + 3);
    ++normal_count_;
  }

  uint32_t resolve(int64_t v, size_t count, IndexUse& use, const char* what) {
    if (v > 0) {
      if (uint64_t(v) > options_.max_elements)
        sc_.fail(std::string(what) + " index " + std::to_string(v) + " is out of range");
      if (v > use.max) {
        use.max = v;
        use.line = sc_.line();
      }
      return uint32_t(v - 1);
    }
    if (v == 0) sc_.fail(std::string(what) + " index 0 is invalid (OBJ indices start at 1)");
    if (-v > int64_t(count))
      sc_.fail(std::string("bad negative ") + what + " index " + std::to_string(v) + ": only " + std::to_string(count) +
               " defined so far");
    return uint32_t(int64_t(count) + v);
  }

  [[noreturn]] void bad_corner(const char* s, const char* e) {
    const char* t = s;
    while (t != e && !is_blank(*t)) ++t;
    sc_.fail("bad corner " + TextScanner::quote(std::string_view(s, size_t(t - s))) +
             " (expected v, v/vt, v//vn or v/vt/vn)");
  }

  // Visits each corner token of an `f` or `l` statement until the line or an inline
  // comment ends: `corner(start, after_vertex, vertex)` reads the rest of the token and
  // returns where it ends.
  template <class Corner>
  void for_each_corner(const char* p, const char* e, Corner&& corner) {
    for (;;) {
      while (p != e && is_blank(*p)) ++p;
      if (p == e) return;
      if (*p == '#') {
        comment(p, e);
        return;
      }
      const char* s = p;
      int64_t v;
      if (!parse_index(p, e, v)) bad_corner(s, e);
      p = corner(s, p, resolve(v, vertex_count_, vertex_use_, "vertex"));
    }
  }

  // Appends an optional per-corner index. The array exists from the first corner that
  // has one; the `before` corners ahead of it get kNone.
  static void push_optional(std::vector<uint32_t>& out, bool& present, size_t before, uint32_t value) {
    if (value != kNone && !present) {
      present = true;
      out.assign(before, kNone);
    }
    if (present) out.push_back(value);
  }

  void face(const char* p, const char* e) {
    const size_t first = m_.corner_vertices.size();
    for_each_corner(p, e, [&](const char* s, const char* q, uint32_t vi) {
      int64_t v;
      uint32_t ti = kNone, ni = kNone;
      if (q != e && *q == '/') {
        ++q;
        if (q == e || *q != '/') {
          if (!parse_index(q, e, v)) bad_corner(s, e);
          ti = resolve(v, texcoord_count_, texcoord_use_, "texture coordinate");
        }
        if (q != e && *q == '/') {
          ++q;
          if (!parse_index(q, e, v)) bad_corner(s, e);
          ni = resolve(v, normal_count_, normal_use_, "normal");
        }
      }
      if (q != e && !is_blank(*q)) bad_corner(s, e);
      push_optional(m_.corner_texcoords, has_corner_texcoords_, m_.corner_vertices.size(), ti);
      push_optional(m_.corner_normals, has_corner_normals_, m_.corner_vertices.size(), ni);
      m_.corner_vertices.push_back(vi);
      return q;
    });
    if (m_.corner_vertices.size() == first) sc_.fail("a face needs at least one vertex");
    if (m_.corner_vertices.size() > options_.max_elements) sc_.fail("too many face corners");
    m_.face_offsets.push_back(uint32_t(m_.corner_vertices.size()));
    if (object_.seen) m_.face_objects.push_back(use(object_));
    if (group_.seen) m_.face_groups.push_back(use(group_));
    if (material_.seen) m_.face_materials.push_back(use(material_));
    if (smoothing_seen_) m_.face_smoothing.push_back(smoothing_);
  }

  void polyline(const char* p, const char* e) {
    Polyline pl;
    bool has_texcoords = false;
    for_each_corner(p, e, [&](const char*, const char* q, uint32_t vi) {
      uint32_t ti = kNone;
      if (q != e && *q == '/') {
        ++q;
        int64_t v;
        if (!parse_index(q, e, v)) sc_.fail("a polyline vertex is v or v/vt");
        ti = resolve(v, texcoord_count_, texcoord_use_, "texture coordinate");
      }
      if (q != e && !is_blank(*q)) sc_.fail("a polyline vertex is v or v/vt");
      push_optional(pl.texcoords, has_texcoords, pl.vertices.size(), ti);
      pl.vertices.push_back(vi);
      return q;
    });
    if (pl.vertices.empty()) sc_.fail("a polyline needs at least one vertex");
    // Raw ids for now: polylines take their place in `names` after all faces (finish()).
    pl.object = object_.raw;
    pl.group = group_.raw;
    pl.material = material_.raw;
    m_.polylines.push_back(std::move(pl));
  }

  // The rest of a statement as one name (obj_statement_argument), its inline comment kept.
  std::string_view rest_as_name(const char* p, const char* e) {
    std::string_view rest(p, size_t(e - p)), comment;
    std::string_view name = obj_statement_argument(rest, &comment);
    if (!comment.empty()) m_.comments.emplace_back(comment.substr(1));
    return name;
  }

  void name_statement(NameState& state, std::vector<uint32_t>& per_face, const char* p, const char* e) {
    std::string_view name = rest_as_name(p, e);
    if (!state.seen) {
      state.seen = true;
      per_face.assign(m_.face_count(), kNone);
    }
    auto [it, added] = raw_ids_.try_emplace(std::string(name), uint32_t(raw_names_.size()));
    if (added) {
      raw_names_.push_back(it->first);
      raw_used_.push_back(kNone);
    }
    state.raw = it->second;
    state.used = raw_used_[state.raw];
  }

  // The index in Mesh::names of a raw name id, adding the name on its first use.
  uint32_t use_raw(uint32_t raw) {
    if (raw == kNone) return kNone;
    if (raw_used_[raw] == kNone) {
      raw_used_[raw] = uint32_t(m_.names.size());
      m_.names.push_back(raw_names_[raw]);
    }
    return raw_used_[raw];
  }

  uint32_t use(NameState& state) {
    if (state.used == kNone) state.used = use_raw(state.raw);
    return state.used;
  }

  void smoothing(const char* p, const char* e) {
    std::string_view arg = rest_as_name(p, e);
    if (arg.empty()) sc_.fail("'s' needs 'off' or a smoothing group number");
    uint32_t value = 0;
    if (!(arg.size() == 3 && (arg[0] | 0x20) == 'o' && (arg[1] | 0x20) == 'f' && (arg[2] | 0x20) == 'f'))
      value = uint32_t(sc_.to_uint(arg, kNone - 1, "smoothing group"));
    if (!smoothing_seen_) {
      smoothing_seen_ = true;
      m_.face_smoothing.assign(m_.face_count(), 0);
    }
    smoothing_ = value;
  }

  void mtllib(const char* p, const char* e) {
    for (;;) {
      while (p != e && is_blank(*p)) ++p;
      if (p == e) break;
      if (*p == '#') {
        comment(p, e);
        break;
      }
      const char* s = p;
      while (p != e && !is_blank(*p)) ++p;
      m_.material_libraries.emplace_back(s, p);
    }
  }

  void check_range(const IndexUse& use, size_t count, const char* what, const char* plural) {
    if (use.max > int64_t(count))
      sc_.fail_at(use.line, std::string(what) + " index " + std::to_string(use.max) +
                                " is out of range (the file has " + std::to_string(count) + " " + plural + ")");
  }

  void finish() {
    check_range(vertex_use_, vertex_count_, "vertex", "vertices");
    check_range(texcoord_use_, texcoord_count_, "texture coordinate", "texture coordinates");
    check_range(normal_use_, normal_count_, "normal", "normals");
    for (Polyline& pl : m_.polylines) {
      pl.object = use_raw(pl.object);
      pl.group = use_raw(pl.group);
      pl.material = use_raw(pl.material);
    }
    if (vertex_count_ > options_.max_elements || texcoord_count_ > options_.max_elements ||
        normal_count_ > options_.max_elements || m_.face_count() > options_.max_elements)
      sc_.fail_at(0, "more elements than the limit of " + std::to_string(options_.max_elements));
  }

  TextScanner sc_;
  const ReadOptions& options_;
  Mesh m_;
  size_t vertex_components_ = 0;
  size_t vertex_count_ = 0, texcoord_count_ = 0, normal_count_ = 0;
  bool has_corner_texcoords_ = false, has_corner_normals_ = false;
  IndexUse vertex_use_, texcoord_use_, normal_use_;
  NameState object_, group_, material_;
  bool smoothing_seen_ = false;
  uint32_t smoothing_ = 0;
  std::unordered_map<std::string, uint32_t> raw_ids_;
  std::vector<std::string> raw_names_;
  std::vector<uint32_t> raw_used_;  // per raw id: its index in Mesh::names, or kNone
};

// --- writing --------------------------------------------------------------------------

[[noreturn]] void unwritable(const std::string& what) { throw std::invalid_argument("cannot write as OBJ: " + what); }

}  // namespace

void check_obj_writable(const Mesh& m) {
  const size_t nv = m.vertex_count(), nc = m.corner_count(), nf = m.face_count();
  if (m.positions.size() % 3 || m.normals.size() % 3) unwritable("positions or normals are not triples");
  if (!m.face_columns.empty()) unwritable("OBJ has no per-face columns ('" + m.face_columns[0].name + "')");
  if (!m.vertex_columns.empty()) {
    const auto& expected = vertex_column_names(m.vertex_columns.size() + 3);
    bool ok = !expected.empty();
    for (size_t i = 0; ok && i < m.vertex_columns.size(); ++i)
      ok = m.vertex_columns[i].name == expected[i] && !m.vertex_columns[i].is_list &&
           m.vertex_columns[i].values.size() == nv;
    if (!ok) unwritable("vertex columns must be 'w', or 'r','g','b' with optional 'a', one value per vertex");
  }
  if (!m.texcoords.empty() && (m.texcoord_dim < 1 || m.texcoord_dim > 3 || m.texcoords.size() % m.texcoord_dim))
    unwritable("texcoord_dim must be 1..3 and divide the texcoords");
  if (m.face_offsets.empty() || m.face_offsets[0] != 0 || m.face_offsets.back() != nc)
    unwritable("face_offsets do not match the corners");
  for (size_t f = 0; f < nf; ++f)
    if (m.face_offsets[f + 1] <= m.face_offsets[f]) unwritable("a face has no corners");
  auto check_pool = [&](const std::vector<uint32_t>& idx, size_t count, const char* what) {
    for (uint32_t i : idx)
      if (i != kNone && i >= count) unwritable(std::string(what) + " index out of range");
  };
  auto check_state = [&](const std::vector<uint32_t>& v, const char* what) {
    if (!v.empty() && v.size() != nf) unwritable(std::string(what) + " needs one entry per face");
    check_pool(v, m.names.size(), what);
  };
  for (uint32_t v : m.corner_vertices)
    if (v >= nv) unwritable("corner vertex out of range");
  if (!m.corner_texcoords.empty() && m.corner_texcoords.size() != nc) unwritable("corner_texcoords size");
  if (!m.corner_normals.empty() && m.corner_normals.size() != nc) unwritable("corner_normals size");
  check_pool(m.corner_texcoords, m.texcoord_count(), "texcoord");
  check_pool(m.corner_normals, m.normal_count(), "normal");
  check_state(m.face_objects, "face_objects");
  check_state(m.face_groups, "face_groups");
  check_state(m.face_materials, "face_materials");
  if (!m.face_smoothing.empty() && m.face_smoothing.size() != nf) unwritable("face_smoothing size");
  for (const Polyline& pl : m.polylines) {
    if (pl.vertices.empty()) unwritable("a polyline has no vertices");
    if (!pl.texcoords.empty() && pl.texcoords.size() != pl.vertices.size()) unwritable("polyline texcoords size");
    for (uint32_t v : pl.vertices)
      if (v >= nv) unwritable("polyline vertex out of range");
    check_pool(pl.texcoords, m.texcoord_count(), "polyline texcoord");
    for (uint32_t n : {pl.object, pl.group, pl.material})
      if (n != kNone && n >= m.names.size()) unwritable("polyline name index out of range");
  }
}

namespace {

// A name as the rest of a statement line. A trailing backslash would read back as a line
// continuation, so it gets a blank after it (trailing blanks are trimmed on reading).
void put_name_line(OutputBuffer& out, std::string_view key, std::string_view name) {
  out.put(key);
  if (!name.empty()) {
    out.put(' ');
    out.put(name);
    if (name.back() == '\\') out.put(' ');
  }
  out.put('\n');
}

// Writes o / g / usemtl when the value changes. A reader cannot return to "unset", so
// kNone after a name is simply not written.
struct NameWriter {
  const char* key;
  uint32_t current = kNone;
  bool written = false;
  void update(OutputBuffer& out, const Mesh& m, uint32_t value) {
    if (value == current || value == kNone) return;
    put_name_line(out, key, m.names[value]);
    current = value;
    written = true;
  }
};

}  // namespace

std::string_view obj_statement_argument(std::string_view rest, std::string_view* comment) {
  size_t b = 0, e = rest.size();
  while (b != e && is_blank(rest[b])) ++b;
  for (size_t q = b; q != e; ++q) {
    if (rest[q] == '#' && (q == b || is_blank(rest[q - 1]))) {
      if (comment) *comment = rest.substr(q);
      e = q;
      break;
    }
  }
  while (e != b && is_blank(rest[e - 1])) --e;
  return rest.substr(b, e - b);
}

const char* obj_only_data(const Mesh& m) {
  if (!m.texcoords.empty()) return "texcoords";
  if (!m.normals.empty()) return "normals";
  if (!m.corner_texcoords.empty()) return "corner_texcoords";
  if (!m.corner_normals.empty()) return "corner_normals";
  if (!m.face_objects.empty()) return "face_objects";
  if (!m.face_groups.empty()) return "face_groups";
  if (!m.face_materials.empty()) return "face_materials";
  if (!m.face_smoothing.empty()) return "face_smoothing";
  if (!m.polylines.empty()) return "polylines";
  if (!m.material_libraries.empty()) return "material_libraries";
  if (!m.names.empty()) return "names";
  return nullptr;
}

Mesh read_obj(std::string_view bytes, const std::string& name, const ReadOptions& options) {
  return ObjReader(bytes, name, options).run();
}

std::string write_obj(const Mesh& m) {
  check_obj_writable(m);
  const size_t nv = m.vertex_count(), nf = m.face_count();
  OutputBuffer out(m.positions.size() * 10 + m.corner_count() * 8 + m.texcoords.size() * 10 + m.normals.size() * 10 +
                   1024);
  for (const std::string& c : m.comments) {
    out.put('#');
    out.put(c);
    out.put('\n');
  }
  for (const std::string& lib : m.material_libraries) put_name_line(out, "mtllib", lib);

  const ObjStyles styles;
  for (size_t v = 0; v < nv; ++v) put_obj_vertex(out, m, v, styles);
  for (size_t t = 0; t < m.texcoord_count(); ++t) put_obj_texcoord(out, m, t, styles);
  for (size_t n = 0; n < m.normal_count(); ++n) put_obj_normal(out, m, n, styles);

  NameWriter object{"o"}, group{"g"}, material{"usemtl"};
  uint32_t smoothing = 0;
  bool smoothing_written = false;
  auto state = [](const std::vector<uint32_t>& v, size_t f) { return v.empty() ? kNone : v[f]; };
  auto write_face = [&](size_t f) {
    object.update(out, m, state(m.face_objects, f));
    group.update(out, m, state(m.face_groups, f));
    material.update(out, m, state(m.face_materials, f));
    if (!m.face_smoothing.empty() && (!smoothing_written || m.face_smoothing[f] != smoothing)) {
      smoothing = m.face_smoothing[f];
      smoothing_written = true;
      out.put("s ");
      out.put_uint(smoothing);
      out.put('\n');
    }
    put_obj_face(out, m, f, styles);
  };
  auto write_polyline = [&](const Polyline& pl) {
    object.update(out, m, pl.object);
    group.update(out, m, pl.group);
    material.update(out, m, pl.material);
    put_obj_polyline(out, m, pl, styles);
  };
  // Which of o/g/usemtl an element has a name for. Once set, a state stays set while
  // reading, so elements are written in an order where these sets only grow: faces and
  // polylines each keep their order, and a polyline goes before a face only if it has
  // strictly fewer states set. Names are interned faces first, then polylines, whatever
  // the interleaving, so this reads back identically.
  auto face_mask = [&](size_t f) {
    return (state(m.face_objects, f) != kNone ? 1 : 0) | (state(m.face_groups, f) != kNone ? 2 : 0) |
           (state(m.face_materials, f) != kNone ? 4 : 0);
  };
  auto polyline_mask = [](const Polyline& pl) {
    return (pl.object != kNone ? 1 : 0) | (pl.group != kNone ? 2 : 0) | (pl.material != kNone ? 4 : 0);
  };
  size_t f = 0, p = 0;
  const size_t np = m.polylines.size();
  while (f < nf || p < np) {
    bool polyline_first = false;
    if (p < np && f < nf) {
      int a = polyline_mask(m.polylines[p]), b = face_mask(f);
      polyline_first = a != b && (a & b) == a;
    }
    if (f == nf || polyline_first) write_polyline(m.polylines[p++]);
    else write_face(f++);
  }
  // A statement that occurred in the file although no face took a name from it still
  // makes its per-face vector non-empty (all kNone); a nameless statement at the end
  // reproduces exactly that.
  if (!m.face_objects.empty() && !object.written) out.put("o\n");
  if (!m.face_groups.empty() && !group.written) out.put("g\n");
  if (!m.face_materials.empty() && !material.written) out.put("usemtl\n");
  return out.take();
}

}  // namespace mvcs::core
