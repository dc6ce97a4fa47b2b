// Wavefront OBJ: polygonal subset (v, vt, vn, f, l, o, g, usemtl, s, mtllib, comments).
//
// Reading
// - v: x y z, or x y z w (vertex Column "w"), or x y z r g b [a] (Columns "r","g","b"
//   [,"a"]); all vertices of a file must have the same number of components.
// - vt: 1 to 3 components, the first sets texcoord_dim; vn: 3 components.
// - f and l corners in the forms v, v/vt, v//vn, v/vt/vn (l: v, v/vt); negative indices
//   are relative to the elements defined so far and stored as absolute 0-based indices.
//   Positive indices may refer forward; all must be in range at the end of the file.
// - o, g, usemtl take the whole rest of the line, trimmed, as one name (may be empty);
//   s takes "off" or a number (0 = off); mtllib appends each name on the line.
// - A line whose last character is a backslash continues on the next line.
// - '#' at the start of a line, or after a blank inside a statement, starts a comment:
//   its text after '#' (without trailing CRs) is appended to Mesh::comments.
// - Any other statement is a ParseError "unsupported OBJ statement 'x'".
// - names holds exactly the names used by some face or polyline, in the order of first
//   use by faces and then by polylines.
//
// Writing: comments, mtllib, v, vt, vn, faces then polylines, with o/g/usemtl/s written
// where their value changes and positive indices. Throws std::invalid_argument for data
// OBJ cannot hold (face columns, vertex columns other than w / r g b [a], faces without
// corners, inconsistent array sizes).
#pragma once

#include <string>
#include <string_view>

#include "core/MeshFile.h"

namespace mvcs::core {

Mesh read_obj(std::string_view bytes, const std::string& name, const ReadOptions& options = {});
std::string write_obj(const Mesh& mesh);
// Throws what write_obj() throws for a mesh OBJ cannot hold.
void check_obj_writable(const Mesh& mesh);

// The argument of an o, g, usemtl or s statement: `rest` (what follows the keyword),
// trimmed of blanks and cut at an inline comment ('#' at its start or after a blank),
// which is returned in `comment` ('#' included) when asked for.
std::string_view obj_statement_argument(std::string_view rest, std::string_view* comment = nullptr);

// The name of the first member that only OBJ can store (texcoords, normals, corner
// attributes, o/g/usemtl/s state, polylines, mtllib) if it holds data, else nullptr:
// the other writers refuse such meshes rather than drop the data.
const char* obj_only_data(const Mesh& mesh);

}  // namespace mvcs::core
