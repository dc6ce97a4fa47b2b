// A mesh file's layout: everything about its bytes that the mesh arrays (core/Mesh.h)
// do not say, so that the arrays plus the layout give back the file byte for byte.
//
// A file is a sequence of items in file order:
// - Literal: bytes copied as they are (headers, comments, blank lines, o/g/usemtl/s
//   statements, anything irregular);
// - Elements: `count` consecutive records of one element kind (an OBJ `v` line, a PLY
//   face line, an STL facet block, a binary PLY body, ...), each written again from the
//   mesh in the format's regular form with `styles` and `eol`, except where an
//   Exception gives its exact bytes. Records are taken in mesh order, one cursor per
//   kind; kRest means every record of the kind not yet written.
// The element kinds, the streams `styles` is indexed by and what `texts` and `strips`
// hold are the format's (core/layout/ObjLayout.h, OffLayout.h, PlyLayout.h, StlLayout.h).
//
// An empty layout (no items) means the format's canonical writer (core/MeshFile.h's
// write_mesh without a layout). A verbatim layout holds the whole file as one literal
// and fits only the mesh it was extracted from (checked by the caller through the
// mesh's content id): the fallback for files the regular forms cannot express.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string_view>
#include <string>
#include <vector>

#include "core/layout/NumberStyle.h"

namespace mvcs::core::layout {

inline constexpr uint32_t kRest = 0xFFFFFFFFu;

struct Item {
  enum class Kind : uint8_t { Literal = 0, Elements = 1 };
  Kind kind = Kind::Literal;
  uint8_t element = 0;  // Elements: the format's element kind
  uint32_t value = 0;   // Literal: index into FileLayout::literals; Elements: count or kRest
  bool operator==(const Item&) const = default;
};

struct Exception {
  uint8_t element = 0;
  uint32_t index = 0;    // the record's index among its kind's records (mesh order)
  uint32_t literal = 0;  // its exact bytes, end of line included: FileLayout::literals
  bool operator==(const Exception&) const = default;
};

struct FileLayout {
  std::vector<Item> items;
  std::vector<std::string> literals;
  std::vector<Exception> exceptions;  // sorted by (element, index), unique
  std::vector<NumberStyle> styles;    // per stream, as the format numbers them
  std::string eol = "\n";             // ends every regular record's lines
  std::vector<std::string> texts;     // fixed pieces of the format's regular records
                                      // (indentation, trailing blanks), as it numbers them
  bool verbatim = false;              // items is one literal: the whole file
  std::vector<int64_t> strips;        // PLY tristrips: the file's index list (-1 restarts)

  bool empty() const { return items.empty() && !verbatim; }
  bool operator==(const FileLayout&) const = default;
};

// Which mesh a layout is written for. Own: the mesh it was extracted from (or one with
// the same values, as a stored version's): every number is spelled in its stream's
// style, which gives back that file exactly. Adapted: another mesh (a merge keeps ours'
// layout): a value the style cannot spell exactly is written in its shortest form.
enum class LayoutFit : uint8_t { Own, Adapted };

// Ends a layout's runs: the last run of each kind says kRest (so a layout does not change
// when only counts do, and records a mesh adds come after its kind's last), and the
// exceptions are sorted by (element, index).
void end_runs(FileLayout& layout, size_t kinds);

// Builds a layout while a format's extractor walks a file record by record.
class LayoutBuilder {
 public:
  // Bytes to copy as they are; consecutive literals become one item.
  void literal(std::string_view bytes);
  // The next record of `element`, whose bytes in the file are `actual` and whose regular
  // form is `regular`: a run entry when they are equal, else an exception.
  void element(uint8_t element, std::string_view actual, std::string_view regular);
  // The layout, with the last run of each kind written as kRest when it ends that
  // kind's records (so that a layout does not change when only counts do).
  FileLayout finish(std::vector<NumberStyle> styles, std::string eol, std::vector<std::string> texts = {});

 private:
  FileLayout layout_;
  std::vector<uint32_t> next_;  // per element kind: records seen
  std::string pending_;         // literal bytes not yet an item
  void flush();
};

// Walks a layout's items for a format's writer: `literal(bytes)` for literal bytes, and
// `record(element, index, exception)` for each record, with the exception's bytes or
// nullptr. `counts[k]` is the mesh's number of records of kind k; after the items, the
// records of each kind no run reached are visited too, in kind order (a layout adapted
// to a larger mesh still writes all of it). Verbatim layouts are not walked.
template <class Literal, class Record>
void walk(const FileLayout& layout, const std::vector<uint32_t>& counts, Literal&& literal, Record&& record) {
  const auto& ex = layout.exceptions;
  std::vector<uint32_t> next(counts.size(), 0);
  std::vector<size_t> cursor(counts.size(), 0);  // per kind: its next exception
  for (size_t k = 0, c = 0; k < counts.size(); ++k) {
    while (c < ex.size() && ex[c].element < k) ++c;
    cursor[k] = c;
  }
  auto visit = [&](uint8_t k, uint32_t end) {
    size_t& c = cursor[k];
    for (uint32_t& i = next[k]; i < end; ++i) {
      while (c < ex.size() && ex[c].element == k && ex[c].index < i) ++c;
      bool hit = c < ex.size() && ex[c].element == k && ex[c].index == i;
      record(k, i, hit ? &layout.literals[ex[c].literal] : static_cast<const std::string*>(nullptr));
    }
  };
  for (const Item& it : layout.items) {
    if (it.kind == Item::Kind::Literal) {
      literal(layout.literals[it.value]);
      continue;
    }
    if (it.element >= counts.size()) continue;
    uint32_t end = it.value == kRest ? counts[it.element]
                                     : uint32_t(std::min<uint64_t>(counts[it.element], uint64_t(next[it.element]) + it.value));
    visit(it.element, end);
  }
  for (uint8_t k = 0; k < counts.size(); ++k) visit(k, counts[k]);
}

}  // namespace mvcs::core::layout
