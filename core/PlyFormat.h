// PLY: ascii, binary_little_endian, binary_big_endian; elements vertex, face, tristrips.
//
// Reading
// - Scalar types and their aliases: char/int8, uchar/uint8, short/int16, ushort/uint16,
//   int/int32, uint/uint32, float/float32, double/float64.
// - "vertex" needs scalar x, y, z (any types; positions_are_float32 iff all are float32).
//   "face" needs one integer list "vertex_indices" or "vertex_index". Every other
//   property of either element, scalar or list, becomes a Column of the same name and
//   types, in declaration order. Mesh::ply records the declared order and types, and
//   whether vertex comes before face.
// - "tristrips" (one integer list "vertex_indices", -1 restarts a strip) is converted to
//   triangles with alternating winding, skipping triangles that repeat a vertex; the
//   result is stored as the face list "property list uchar int vertex_indices".
// - Other elements are a ParseError "unsupported PLY element 'x'".
// - "comment TEXT" adds TEXT (after one blank) to Mesh::comments; an "obj_info ..." line
//   is kept whole, "obj_info" included.
// - Counts above ReadOptions::max_elements, or more than the remaining bytes can hold,
//   are refused before allocating. Indices must be in [0, vertex count). ASCII values of
//   integer properties must be integers in the type's range; of float properties, the
//   nearest float (beyond float range is an error); of double properties, the nearest
//   double. Binary floats are widened bit-exactly. So a Float32 value is always exactly
//   a float, whatever the encoding.
// - Errors in binary data have line 0 and give the byte offset in the message.
//
// Writing: ASCII floats in the shortest text that reads back to the same float (or
// double). The encoding, element order and types of Mesh::ply, whose non-position,
// non-index properties must name the columns in order; a mesh without such a layout
// (e.g. read from another format) gets x y z (float, or double unless
// positions_are_float32), "vertex_indices" and its columns. Integer columns are written
// as their type (values are converted). Throws std::invalid_argument for data PLY cannot
// hold (see obj_only_data()) or a list longer than its count type allows.
#pragma once

#include <string>
#include <string_view>

#include "core/MeshFile.h"

namespace mvcs::core {
namespace ply {
struct Strips;
}

// With `strips`, also the file's tristrips as they are (core/PlyWriter.h), for layouts.
Mesh read_ply(std::string_view bytes, const std::string& name, const ReadOptions& options = {},
              ply::Strips* strips = nullptr);
std::string write_ply(const Mesh& mesh);

}  // namespace mvcs::core
