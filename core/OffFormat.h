// OFF (Object File Format), ASCII: OFF, COFF, NOFF, CNOFF and the ST / 4 variants.
//
// Reading
// - The keyword is [ST][C][N][4]OFF with its letters in any order (kept verbatim in
//   Mesh::off_keyword); nOFF and binary OFF are refused. Counts "V F E" follow on the
//   same line or later ones; '#' starts a comment anywhere (kept in Mesh::comments).
// - Elements are read as tokens, so one may span lines. A vertex is
//   x y z [w (4)] [nx ny nz (N)] [r g b [a] (C)] [s t (ST)]; the extra values become
//   vertex Columns "w", "nx","ny","nz", "r","g","b"["a"], "s","t" (Float64). With C the
//   colour values are the rest of the vertex's last line (3 or 4, the same for every
//   vertex).
// - A face is "n i1 ... in"; values after in on its line are its colour, kept in a
//   Float64 list face Column "color" (present only if some face has one).
// - Counts beyond ReadOptions::max_elements or the bytes left are refused before any
//   allocation. A nonzero edge count is kept as decimal text in Mesh::header.
//
// Writing: the keyword line, comments, counts, one vertex and one face per line. Throws
// std::invalid_argument when the columns do not match the keyword, or for data OFF
// cannot hold (texcoords, normals pools, corner attributes, polylines, other columns).
#pragma once

#include <string>
#include <string_view>

#include "core/MeshFile.h"
#include "core/OutputBuffer.h"
#include "core/layout/NumberStyle.h"

namespace mvcs::core {

// True for the keywords read_off() accepts.
bool is_off_keyword(std::string_view word);

Mesh read_off(std::string_view bytes, const std::string& name, const ReadOptions& options = {});
std::string write_off(const Mesh& mesh);

// The regular form of an OFF vertex or face line (shared with core/layout/OffLayout.h):
// values separated by one blank, then the suffix (trailing blanks) and `eol`. `color` is
// the mesh's face column "color", or nullptr.
struct OffStyles {
  layout::NumberStyle positions, columns, colors;
  std::string_view vertex_suffix, face_suffix, eol = "\n";
};
// Throws what write_off() throws for a mesh OFF cannot hold; returns its "color" column.
const Column* check_off_writable(const Mesh& m);
void put_off_vertex(OutputBuffer& out, const Mesh& m, size_t v, const OffStyles& s);
void put_off_face(OutputBuffer& out, const Mesh& m, size_t f, const Column* color, const OffStyles& s);

}  // namespace mvcs::core
