#include "core/layout/OffLayout.h"

#include "core/OffFormat.h"
#include "core/layout/TextLines.h"

namespace mvcs::core::layout {
namespace {

constexpr size_t kSampleRows = 256;

// The blanks that end a line's text.
std::string_view trailing_blanks(std::string_view text) {
  size_t e = text.size();
  while (e && is_blank(text[e - 1])) --e;
  return text.substr(e);
}

// Words of a line before any comment.
std::vector<std::string_view> words(std::string_view text) {
  std::vector<std::string_view> out;
  std::string_view rest = text;
  for (std::string_view w = first_word(rest, &rest); !w.empty() && w[0] != '#'; w = first_word(rest, &rest))
    out.push_back(w);
  return out;
}

OffStyles styles_of(const FileLayout& l) {
  OffStyles s;
  auto at = [&](size_t i) { return i < l.styles.size() ? l.styles[i] : NumberStyle{}; };
  s.positions = at(0);
  s.columns = at(1);
  s.colors = at(2);
  if (l.texts.size() > 0) s.vertex_suffix = l.texts[0];
  if (l.texts.size() > 1) s.face_suffix = l.texts[1];
  s.eol = l.eol;
  return s;
}

void put_record(OutputBuffer& out, const Mesh& m, uint8_t kind, size_t i, const Column* color, const OffStyles& s) {
  if (kind == kOffVertex) put_off_vertex(out, m, i, s);
  else put_off_face(out, m, i, color, s);
}

}  // namespace

FileLayout extract_off_layout(std::string_view bytes, const Mesh& m, const std::vector<NumberStyle>* given) {
  const Column* color = check_off_writable(m);
  LayoutBuilder b;
  TextLines lines(bytes);
  TextLine line;
  // The header: keyword, vertex, face and edge counts, on as many lines as they take.
  for (size_t header_words = 0; header_words < 4 && lines.next(line);) header_words += words(line.text).size();
  b.literal(bytes.substr(0, lines.offset()));
  const size_t body = lines.offset();

  const size_t counts[2] = {m.vertex_count(), m.face_count()};
  std::vector<NumberSample> samples[3];
  std::string suffix[2];
  bool suffix_seen[2] = {false, false};
  {
    TextLines scan(bytes.substr(body));
    size_t kind = 0, seen = 0;
    while (kind < 2 && scan.next(line)) {
      std::vector<std::string_view> w = words(line.text);
      if (w.empty()) continue;
      while (kind < 2 && seen == counts[kind]) ++kind, seen = 0;
      if (kind == 2) break;
      if (!suffix_seen[kind]) suffix[kind] = std::string(trailing_blanks(line.text)), suffix_seen[kind] = true;
      size_t i = seen++;
      if (i >= kSampleRows) continue;
      if (kind == kOffVertex) {
        for (size_t k = 0; k < w.size() && k < 3 + m.vertex_columns.size(); ++k)
          samples[k < 3 ? 0 : 1].push_back({w[k], k < 3 ? m.positions[3 * i + k] : m.vertex_columns[k - 3].values[i]});
      } else if (color && w.size() > m.face_size(i) + 1) {
        for (size_t k = m.face_size(i) + 1, c = color->offsets[i]; k < w.size() && c < color->offsets[i + 1]; ++k, ++c)
          samples[2].push_back({w[k], color->values[c]});
      }
    }
  }
  std::vector<NumberStyle> styles{detect(samples[0]), detect(samples[1]), detect(samples[2])};
  if (given) styles = *given;
  FileLayout probe;
  probe.styles = styles;
  probe.texts = {suffix[0], suffix[1]};
  probe.eol = detect_eol(bytes);
  const OffStyles st = styles_of(probe);

  OutputBuffer regular(256);
  regular.trust_styles();  // compared with the file's own bytes below
  TextLines scan(bytes.substr(body));
  size_t kind = 0, seen = 0;
  while (scan.next(line)) {
    while (kind < 2 && seen == counts[kind]) ++kind, seen = 0;
    if (kind == 2 || words(line.text).empty()) {
      b.literal(line.bytes);
      continue;
    }
    regular.clear();
    put_record(regular, m, uint8_t(kind), seen++, color, st);
    b.element(uint8_t(kind), line.bytes, regular.view());
  }
  return b.finish(std::move(styles), probe.eol, {suffix[0], suffix[1]});
}

std::string write_off(const Mesh& m, const FileLayout& layout, LayoutFit fit, const ByteSink* sink) {
  const Column* color = check_off_writable(m);
  const OffStyles st = styles_of(layout);
  OutputBuffer out(m.positions.size() * 10 + m.corner_count() * 8 + 1024, sink);
  if (fit == LayoutFit::Own) out.trust_styles();
  walk(
      layout, {uint32_t(m.vertex_count()), uint32_t(m.face_count())}, [&](const std::string& bytes) { out.put(bytes); },
      [&](uint8_t kind, uint32_t i, const std::string* exact) {
        if (exact) out.put(*exact);
        else put_record(out, m, kind, i, color, st);
      });
  return out.finish();
}

}  // namespace mvcs::core::layout
