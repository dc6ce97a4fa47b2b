#include "core/layout/PlyLayout.h"

#include "core/OutputBuffer.h"
#include "core/PlyFormat.h"
#include "core/PlyWriter.h"
#include "core/layout/TextLines.h"

namespace mvcs::core::layout {
namespace {

constexpr size_t kSampleRows = 256;

bool is_float(ScalarType t) { return t == ScalarType::Float32 || t == ScalarType::Float64; }

// The value of field k of row i for style detection; nullopt for integers and lists.
bool field_value(const Mesh& m, const ply::Field& f, size_t i, double& v) {
  if (f.decl.is_list || !is_float(f.decl.type)) return false;
  switch (f.role) {
    case ply::Role::X:
    case ply::Role::Y:
    case ply::Role::Z: v = m.positions[3 * i + size_t(f.role)]; return true;
    case ply::Role::Column: v = f.column->values[i]; return true;
    default: return false;
  }
}

// Samples of each float field of the first rows of one element, from their lines.
void sample_rows(const Mesh& m, const std::vector<ply::Field>& fields, const std::vector<std::string_view>& rows,
                 std::vector<std::vector<NumberSample>>& out) {
  out.assign(fields.size(), {});
  std::vector<std::string_view> tokens;
  for (size_t i = 0; i < rows.size(); ++i) {
    tokens.clear();
    std::string_view rest = rows[i];
    for (std::string_view w = first_word(rest, &rest); !w.empty(); w = first_word(rest, &rest)) tokens.push_back(w);
    size_t t = 0;
    for (size_t k = 0; k < fields.size() && t < tokens.size(); ++k) {
      const ply::Field& f = fields[k];
      if (f.decl.is_list) {
        t += 1 + size_t(std::strtoull(std::string(tokens[t]).c_str(), nullptr, 10));
        continue;
      }
      double v;
      if (field_value(m, f, i, v)) out[k].push_back({tokens[t], v, f.decl.type == ScalarType::Float32});
      ++t;
    }
  }
}

}  // namespace

FileLayout extract_ply_layout(std::string_view bytes, const Mesh& m, const std::vector<NumberStyle>* given) {
  LayoutBuilder b;
  TextLines lines(bytes);
  TextLine line;
  bool has_strips = false;
  while (lines.next(line)) {
    std::string_view rest, word = first_word(line.text, &rest);
    if (word == "element" && first_word(rest) == "tristrips") has_strips = true;
    if (word == "end_header") break;
  }
  b.literal(bytes.substr(0, lines.offset()));
  std::string_view body = bytes.substr(lines.offset());
  const std::string eol = detect_eol(bytes);

  ply::Strips strips;
  if (has_strips) read_ply(bytes, "<layout>", {}, &strips);
  ply::PlyWriter w(m);
  const auto& vf = w.fields(true);
  const auto& ff = w.fields(false);
  const uint8_t order[2] = {w.vertex_first() ? kPlyVertex : kPlyFace, w.vertex_first() ? kPlyFace : kPlyVertex};
  const size_t counts[2] = {m.vertex_count(), has_strips ? strips.row_lengths.size() : m.face_count()};

  std::vector<NumberStyle> styles(vf.size() + ff.size());
  if (!w.ascii()) {
    for (uint8_t k : order) b.element(k, {}, {});
    FileLayout l = b.finish(std::move(styles), eol);
    l.exceptions.clear();
    if (has_strips) l.strips = strips.flatten();
    return l;
  }

  // Rows are lines: first the style of each float field, from the first rows' tokens.
  std::vector<std::string_view> rows[2];
  {
    TextLines scan(body);
    TextLine l;
    size_t element = 0, seen = 0;
    while (element < 2 && scan.next(l)) {
      if (first_word(l.text).empty()) continue;
      while (element < 2 && seen == counts[order[element]]) ++element, seen = 0;
      if (element == 2) break;
      if (seen++ < kSampleRows) rows[order[element]].push_back(l.text);
    }
  }
  std::vector<std::vector<NumberSample>> samples;
  sample_rows(m, vf, rows[kPlyVertex], samples);
  for (size_t k = 0; k < vf.size(); ++k) styles[k] = detect(samples[k]);
  if (!has_strips) {
    sample_rows(m, ff, rows[kPlyFace], samples);
    for (size_t k = 0; k < ff.size(); ++k) styles[vf.size() + k] = detect(samples[k]);
  }
  if (given && given->size() == styles.size()) styles = *given;

  OutputBuffer regular(256);
  regular.trust_styles();  // compared with the file's own bytes below
  TextLines scan(body);
  size_t element = 0, seen = 0, strip_value = 0;
  while (scan.next(line)) {
    while (element < 2 && seen == counts[order[element]]) ++element, seen = 0;
    if (element == 2 || first_word(line.text).empty()) {
      b.literal(line.bytes);
      continue;
    }
    const uint8_t k = order[element];
    regular.clear();
    if (k == kPlyVertex) {
      w.row(regular, true, seen, styles.data(), vf.size(), eol);
    } else if (has_strips) {
      w.strip_row(regular, strips, seen, strip_value, eol);
      strip_value += strips.row_lengths[seen];
    } else {
      w.row(regular, false, seen, styles.data() + vf.size(), ff.size(), eol);
    }
    ++seen;
    b.element(k, line.bytes, regular.view());
  }
  FileLayout l = b.finish(std::move(styles), eol);
  if (has_strips) l.strips = strips.flatten();
  return l;
}

std::string write_ply(const Mesh& m, const FileLayout& layout, LayoutFit fit, const ByteSink* sink) {
  ply::PlyWriter w(m);
  const size_t nvf = w.fields(true).size(), nff = w.fields(false).size();
  std::vector<NumberStyle> styles = layout.styles;
  styles.resize(nvf + nff);
  const bool has_strips = !layout.strips.empty();
  const ply::Strips strips = has_strips ? ply::Strips::unflatten(layout.strips) : ply::Strips{};
  const std::vector<uint32_t> counts = {uint32_t(m.vertex_count()),
                                        uint32_t(has_strips ? strips.row_lengths.size() : m.face_count())};
  OutputBuffer out(m.positions.size() * 6 + m.corner_count() * 6 + 1024, sink);
  if (fit == LayoutFit::Own) out.trust_styles();
  size_t strip_value = 0;
  walk(
      layout, counts, [&](const std::string& bytes) { out.put(bytes); },
      [&](uint8_t kind, uint32_t i, const std::string* exact) {
        if (kind == kPlyFace && has_strips) {
          if (exact) out.put(*exact);
          else w.strip_row(out, strips, i, strip_value, layout.eol);
          strip_value += strips.row_lengths[i];
          return;
        }
        if (exact) return out.put(*exact);
        if (kind == kPlyVertex) w.row(out, true, i, styles.data(), nvf, layout.eol);
        else w.row(out, false, i, styles.data() + nvf, nff, layout.eol);
      });
  return out.finish();
}

}  // namespace mvcs::core::layout
