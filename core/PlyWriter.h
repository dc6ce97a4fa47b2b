// Writing PLY: the canonical file (core/PlyFormat.h's write_ply) and the records a
// layout (core/layout/PlyLayout.h) is made of.
//
// Records: kind 0 is a row of the vertex element, kind 1 a row of the face element, or
// of the tristrips element when the layout carries strips. An ASCII row is one line, its
// values separated by one blank and its floats spelled in the row's styles (integer
// values are always plain decimals); a binary row is its values' bytes.
//
// The constructor validates the mesh and throws std::invalid_argument for data PLY
// cannot hold. The writer borrows the mesh, which must outlive it.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "core/Mesh.h"
#include "core/OutputBuffer.h"
#include "core/PlyTypes.h"
#include "core/layout/NumberStyle.h"

namespace mvcs::core::ply {

// One property as written: where its values come from.
struct Field {
  PlyProperty decl;
  Role role;
  const Column* column = nullptr;
};

// Tristrips as a layout keeps them (FileLayout::strips): the list's count and index
// types, the number of rows, each row's length, then every row's values (-1 restarts).
struct Strips {
  ScalarType count_type = ScalarType::Int32, index_type = ScalarType::Int32;
  std::vector<uint64_t> row_lengths;
  std::vector<int64_t> values;
  std::vector<int64_t> flatten() const;
  static Strips unflatten(const std::vector<int64_t>& flat);
};

class PlyWriter {
 public:
  explicit PlyWriter(const Mesh& m);

  // The whole file in canonical form.
  std::string write();

  const std::vector<Field>& fields(bool vertex) const { return vertex ? vertex_fields_ : face_fields_; }
  bool vertex_first() const { return vertex_first_; }
  bool ascii() const { return ascii_; }

  // Row i of the vertex (or face) element; for ASCII, floats of field k in styles[k]
  // (Shortest when absent) and the line ended by `eol`.
  void row(OutputBuffer& out, bool vertex, size_t i, const layout::NumberStyle* styles, size_t nstyles,
           std::string_view eol) const;
  // Row i of a tristrips element.
  void strip_row(OutputBuffer& out, const Strips& strips, size_t row, size_t first_value, std::string_view eol) const;

 private:
  void header(OutputBuffer& out) const;
  void declare(OutputBuffer& out, std::string_view element, size_t count, const std::vector<Field>& fields) const;
  void value(OutputBuffer& out, ScalarType t, double v, const layout::NumberStyle* style) const;
  void count(OutputBuffer& out, ScalarType t, size_t n, const std::string& what) const;

  const Mesh& m_;
  bool ascii_, big_, has_vertex_ = false, has_face_ = false, vertex_first_ = true;
  std::vector<Field> vertex_fields_, face_fields_;
};

}  // namespace mvcs::core::ply
