#include "core/layout/ObjLayout.h"

#include <optional>
#include <stdexcept>

#include "core/ObjFormat.h"
#include "core/ObjRecords.h"
#include "core/OutputBuffer.h"
#include "core/layout/TextLines.h"

namespace mvcs::core::layout {
namespace {

constexpr std::string_view kBom = "\xEF\xBB\xBF";
constexpr size_t kSamplesPerStream = 256;

std::optional<uint8_t> record_kind(std::string_view word) {
  if (word == "v") return kObjVertex;
  if (word == "vt") return kObjTexcoord;
  if (word == "vn") return kObjNormal;
  if (word == "f") return kObjFace;
  if (word == "l") return kObjPolyline;
  return std::nullopt;
}

// A record's bytes: its line, and the lines it continues onto (a backslash before the
// end of line joins the next one, as the reader does; a comment never continues).
TextLine next_record(TextLines& lines, const TextLine& first) {
  TextLine r = first;
  std::string_view text = first.text;
  TextLine more;
  while (!text.empty() && text.back() == '\\' && lines.next(more)) {
    r.bytes = std::string_view(r.bytes.data(), size_t(more.bytes.data() + more.bytes.size() - r.bytes.data()));
    text = more.text;
  }
  return r;
}

// Numbers of one record for style detection: the tokens after the keyword, paired with
// the values the reader took from them.
void sample(std::string_view rest, const double* values, size_t n, size_t first_column, const double* column_values,
            std::vector<NumberSample>& main, std::vector<NumberSample>& columns) {
  size_t i = 0, p = 0;
  while (p < rest.size()) {
    while (p < rest.size() && is_blank(rest[p])) ++p;
    if (p == rest.size() || rest[p] == '#') return;
    size_t e = p;
    while (e < rest.size() && !is_blank(rest[e])) ++e;
    std::string_view tok = rest.substr(p, e - p);
    if (i < first_column && i < n) main.push_back({tok, values[i]});
    else if (column_values && i >= first_column) columns.push_back({tok, column_values[i - first_column]});
    ++i;
    p = e;
  }
}

struct Samples {
  std::vector<NumberSample> streams[kObjStreams];
};

Samples collect_samples(std::string_view body, const Mesh& m) {
  Samples s;
  const size_t dim = m.texcoord_dim, ncols = m.vertex_columns.size();
  size_t next[5] = {0, 0, 0, 0, 0};
  const size_t want[3] = {m.vertex_count(), m.texcoord_count(), m.normal_count()};
  std::vector<double> cols(ncols);
  TextLines lines(body);
  TextLine line;
  while (lines.next(line)) {
    if (next[0] >= std::min(want[0], kSamplesPerStream) && next[1] >= std::min(want[1], kSamplesPerStream) &&
        next[2] >= std::min(want[2], kSamplesPerStream))
      break;
    std::string_view rest;
    auto kind = record_kind(first_word(line.text, &rest));
    if (!kind || *kind > kObjNormal) continue;
    size_t i = next[*kind]++;
    if (i >= kSamplesPerStream || i >= want[*kind]) continue;
    if (*kind == kObjVertex) {
      for (size_t c = 0; c < ncols; ++c) cols[c] = m.vertex_columns[c].values[i];
      sample(rest, &m.positions[3 * i], 3, 3, ncols ? cols.data() : nullptr, s.streams[0], s.streams[1]);
    } else if (*kind == kObjTexcoord) {
      std::vector<NumberSample> none;
      sample(rest, &m.texcoords[dim * i], dim, dim, nullptr, s.streams[2], none);
    } else {
      std::vector<NumberSample> none;
      sample(rest, &m.normals[3 * i], 3, 3, nullptr, s.streams[3], none);
    }
  }
  return s;
}

ObjStyles styles_of(const FileLayout& layout) {
  ObjStyles s;
  auto at = [&](size_t i) { return i < layout.styles.size() ? layout.styles[i] : NumberStyle{}; };
  s.positions = at(0);
  s.columns = at(1);
  s.texcoords = at(2);
  s.normals = at(3);
  s.eol = layout.eol;
  return s;
}

void put_record(OutputBuffer& out, const Mesh& m, uint8_t kind, uint32_t i, const ObjStyles& st) {
  switch (kind) {
    case kObjVertex: return put_obj_vertex(out, m, i, st);
    case kObjTexcoord: return put_obj_texcoord(out, m, i, st);
    case kObjNormal: return put_obj_normal(out, m, i, st);
    case kObjFace: return put_obj_face(out, m, i, st);
    case kObjPolyline: return put_obj_polyline(out, m, m.polylines[i], st);
  }
}

// The o / g / usemtl / s state a reader has at a point of the file, as the literals
// written so far set it (nullopt: never stated) and as the writer adds to it.
struct FaceState {
  std::optional<std::string> names[3];  // object, group, material
  uint32_t smoothing = kNone;  // never set: a face that wants a group, even 0, gets its statement
  std::string smoothing_off = "0";  // how the file spells smoothing group 0

  void apply(std::string_view literal) {
    TextLines lines(literal);
    TextLine line;
    while (lines.next(line)) {
      std::string_view rest;
      std::string_view word = first_word(line.text, &rest);
      int which = word == "o" ? 0 : word == "g" ? 1 : word == "usemtl" ? 2 : word == "s" ? 3 : -1;
      if (which < 0) continue;
      std::string_view arg = obj_statement_argument(rest);
      if (which < 3) {
        names[which] = std::string(arg);
      } else if (arg.size() == 3 && (arg[0] | 0x20) == 'o' && (arg[1] | 0x20) == 'f' && (arg[2] | 0x20) == 'f') {
        smoothing = 0;
        smoothing_off = std::string(arg);
      } else {
        smoothing = uint32_t(std::strtoul(std::string(arg).c_str(), nullptr, 10));
      }
    }
  }

  // Writes the statements that take the state to what element `names_of` needs.
  void reconcile(OutputBuffer& out, const Mesh& m, const uint32_t (&want)[3], const uint32_t* want_smoothing,
                 std::string_view eol) {
    static constexpr std::string_view kKeys[3] = {"o", "g", "usemtl"};
    for (int k = 0; k < 3; ++k) {
      if (want[k] == kNone || (names[k] && *names[k] == m.names[want[k]])) continue;
      out.put(kKeys[k]);
      if (!m.names[want[k]].empty()) {
        out.put(' ');
        out.put(m.names[want[k]]);
      }
      out.put(eol);
      names[k] = m.names[want[k]];
    }
    if (want_smoothing && *want_smoothing != smoothing) {
      out.put("s ");
      if (*want_smoothing == 0) out.put(smoothing_off);
      else out.put_uint(*want_smoothing);
      out.put(eol);
      smoothing = *want_smoothing;
    }
  }
};

uint32_t state_at(const std::vector<uint32_t>& v, size_t f) { return v.empty() ? kNone : v[f]; }

}  // namespace

FileLayout extract_obj_layout(std::string_view bytes, const Mesh& m, const std::vector<NumberStyle>* given) {
  LayoutBuilder b;
  std::string_view body = bytes;
  if (body.substr(0, kBom.size()) == kBom) {
    b.literal(kBom);
    body.remove_prefix(kBom.size());
  }
  Samples samples = collect_samples(body, m);
  std::vector<NumberStyle> styles;
  for (const auto& s : samples.streams) styles.push_back(detect(s));
  if (given) styles = *given;
  FileLayout probe;
  probe.styles = styles;
  probe.eol = detect_eol(body);
  const ObjStyles st = styles_of(probe);

  const uint32_t counts[5] = {uint32_t(m.vertex_count()), uint32_t(m.texcoord_count()), uint32_t(m.normal_count()),
                              uint32_t(m.face_count()), uint32_t(m.polylines.size())};
  uint32_t next[5] = {0, 0, 0, 0, 0};
  OutputBuffer regular(256);
  regular.trust_styles();  // compared with the file's own bytes below
  TextLines lines(body);
  TextLine line;
  while (lines.next(line)) {
    std::string_view word = first_word(line.text);
    const bool statement = !word.empty() && word[0] != '#';
    TextLine rec = statement ? next_record(lines, line) : line;
    auto kind = statement ? record_kind(word) : std::nullopt;
    if (!kind || next[*kind] >= counts[*kind]) {
      b.literal(rec.bytes);
      continue;
    }
    regular.clear();
    put_record(regular, m, *kind, next[*kind]++, st);
    b.element(*kind, rec.bytes, regular.view());
  }
  return b.finish(std::move(styles), probe.eol);
}

std::string write_obj(const Mesh& m, const FileLayout& layout, LayoutFit fit, const ByteSink* sink) {
  if (layout.verbatim) return hand_on(layout.literals.empty() ? std::string() : layout.literals[0], sink);
  if (layout.empty()) return hand_on(core::write_obj(m), sink);
  check_obj_writable(m);
  const ObjStyles st = styles_of(layout);
  OutputBuffer out(m.positions.size() * 10 + m.corner_count() * 8 + m.texcoords.size() * 10 + m.normals.size() * 10 +
                   1024, sink);
  if (fit == LayoutFit::Own) out.trust_styles();
  FaceState state;
  const std::vector<uint32_t> counts = {uint32_t(m.vertex_count()), uint32_t(m.texcoord_count()),
                                        uint32_t(m.normal_count()), uint32_t(m.face_count()),
                                        uint32_t(m.polylines.size())};
  walk(
      layout, counts,
      [&](const std::string& bytes) {
        out.put(bytes);
        state.apply(bytes);
      },
      [&](uint8_t kind, uint32_t i, const std::string* exact) {
        if (kind == kObjFace) {
          const uint32_t want[3] = {state_at(m.face_objects, i), state_at(m.face_groups, i),
                                    state_at(m.face_materials, i)};
          state.reconcile(out, m, want, m.face_smoothing.empty() ? nullptr : &m.face_smoothing[i], st.eol);
        } else if (kind == kObjPolyline) {
          const Polyline& pl = m.polylines[i];
          const uint32_t want[3] = {pl.object, pl.group, pl.material};
          state.reconcile(out, m, want, nullptr, st.eol);
        }
        if (exact) out.put(*exact);
        else put_record(out, m, kind, i, st);
      });
  return out.finish();
}

}  // namespace mvcs::core::layout
