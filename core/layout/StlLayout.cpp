#include "core/layout/StlLayout.h"

#include "core/StlFormat.h"
#include "core/layout/TextLines.h"

namespace mvcs::core::layout {
namespace {

constexpr size_t kSampleFacets = 256;

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if ((a[i] | 0x20) != (b[i] | 0x20)) return false;
  return true;
}

std::string_view indent(std::string_view text) {
  size_t b = 0;
  while (b < text.size() && is_blank(text[b])) ++b;
  return text.substr(0, b);
}

StlStyles styles_of(const FileLayout& l) {
  StlStyles s;
  if (l.styles.size() > 0) s.normals = l.styles[0];
  if (l.styles.size() > 1) s.positions = l.styles[1];
  for (size_t i = 0; i < 5 && i < l.texts.size(); ++i) s.indents[i] = l.texts[i];
  s.eol = l.eol;
  return s;
}

// A facet block: its lines from "facet" through "endfacet" (or the end of the file).
struct Facet {
  std::string_view bytes;
  std::vector<std::string_view> lines;  // texts
};

bool next_facet(TextLines& lines, const TextLine& first, Facet& f) {
  f.lines = {first.text};
  const char* begin = first.bytes.data();
  const char* end = begin + first.bytes.size();
  TextLine l;
  while (!iequals(first_word(f.lines.back()), "endfacet") && lines.next(l)) {
    f.lines.push_back(l.text);
    end = l.bytes.data() + l.bytes.size();
  }
  f.bytes = std::string_view(begin, size_t(end - begin));
  return true;
}

void sample(const Mesh& m, const StlNormals& n, size_t f, const Facet& facet, std::vector<NumberSample>& normals,
            std::vector<NumberSample>& positions) {
  std::string_view rest;
  first_word(facet.lines[0], &rest);  // facet
  first_word(rest, &rest);            // normal
  for (int k = 0; k < 3 && n.column[k]; ++k) {
    std::string_view w = first_word(rest, &rest);
    if (w.empty()) return;
    normals.push_back({w, n.column[k]->values[f]});
  }
  uint32_t c = m.face_offsets[f];
  for (std::string_view line : facet.lines) {
    if (!iequals(first_word(line, &rest), "vertex") || c >= m.face_offsets[f + 1]) continue;
    const double* p = m.positions.data() + 3 * size_t(m.corner_vertices[c++]);
    for (int k = 0; k < 3; ++k) {
      std::string_view w = first_word(rest, &rest);
      if (w.empty()) break;
      positions.push_back({w, p[k]});
    }
  }
}

}  // namespace

FileLayout extract_stl_layout(std::string_view bytes, const Mesh& m, const std::vector<NumberStyle>* given) {
  if (m.encoding != Encoding::Ascii) return {};
  const StlNormals normals = stl_normals(m);
  const size_t nf = m.face_count();
  std::vector<NumberSample> samples[2];
  std::vector<std::string> indents;
  {
    TextLines lines(bytes);
    TextLine line;
    size_t f = 0;
    Facet facet;
    while (f < std::min(nf, kSampleFacets) && lines.next(line)) {
      if (!iequals(first_word(line.text), "facet")) continue;
      next_facet(lines, line, facet);
      if (f == 0 && facet.lines.size() >= 5)
        indents = {std::string(indent(facet.lines[0])), std::string(indent(facet.lines[1])),
                   std::string(indent(facet.lines[2])), std::string(indent(facet.lines[facet.lines.size() - 2])),
                   std::string(indent(facet.lines.back()))};
      sample(m, normals, f++, facet, samples[0], samples[1]);
    }
  }
  std::vector<NumberStyle> styles{detect(samples[0]), detect(samples[1])};
  if (given) styles = *given;
  FileLayout probe;
  probe.styles = styles;
  probe.texts = indents;
  probe.eol = detect_eol(bytes);
  const StlStyles st = styles_of(probe);

  LayoutBuilder b;
  OutputBuffer regular(512);
  regular.trust_styles();  // compared with the file's own bytes below
  TextLines lines(bytes);
  TextLine line;
  size_t f = 0;
  Facet facet;
  while (lines.next(line)) {
    if (f == nf || !iequals(first_word(line.text), "facet")) {
      b.literal(line.bytes);
      continue;
    }
    next_facet(lines, line, facet);
    regular.clear();
    put_stl_facet(regular, m, f++, normals, st);
    b.element(kStlFacet, facet.bytes, regular.view());
  }
  return b.finish(std::move(styles), probe.eol, std::move(indents));
}

std::string write_stl(const Mesh& m, const FileLayout& layout, LayoutFit fit, const ByteSink* sink) {
  if (m.encoding != Encoding::Ascii) return hand_on(core::write_stl(m), sink);
  check_stl_writable(m);
  const StlNormals normals = stl_normals(m);
  const StlStyles st = styles_of(layout);
  OutputBuffer out(m.corner_count() * 60 + m.face_count() * 80 + 64, sink);
  if (fit == LayoutFit::Own) out.trust_styles();
  walk(
      layout, {uint32_t(m.face_count())}, [&](const std::string& bytes) { out.put(bytes); },
      [&](uint8_t, uint32_t f, const std::string* exact) {
        if (exact) out.put(*exact);
        else put_stl_facet(out, m, f, normals, st);
      });
  return out.finish();
}

}  // namespace mvcs::core::layout
