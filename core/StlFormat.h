// STL: binary (little endian) and ASCII.
//
// Reading
// - Binary when the size is exactly 84 + 50 * (the triangle count at byte 80); else ASCII
//   when the text starts with "solid" (after blanks); else a ParseError giving the
//   count, the size it implies and the actual size. A file that starts with "solid",
//   fails as ASCII and contains NUL bytes is reported as a binary size mismatch.
// - Corners with identical position bits are welded into one vertex; vertices are
//   numbered in order of first appearance.
// - Binary: Mesh::header is the 80-byte header verbatim; positions_are_float32; face
//   Columns "nx","ny","nz" (Float32) and "attribute" (UInt16).
// - ASCII: Mesh::header is the rest of the "solid" line after one blank; facets have 3 or
//   more vertices; face Columns "nx","ny","nz" (Float64); keywords are case-insensitive;
//   "endsolid" must end the file.
//
// Writing: the same kind again (Encoding::Ascii or BinaryLittleEndian). Binary needs
// triangles. Throws std::invalid_argument for data STL cannot hold (vertex columns,
// other face columns, obj_only_data()) or faces it cannot express.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "core/MeshFile.h"
#include "core/OutputBuffer.h"
#include "core/layout/NumberStyle.h"

namespace mvcs::core {

// True when the bytes have the exact size of a binary STL with the triangle count they
// state.
bool is_binary_stl_size(std::string_view bytes);

// Raises the ParseError read_stl() would, when the first bytes of a file of `size` bytes
// already decide it (not binary by its size and count, and not text starting "solid", or
// ASCII with a NUL byte); returns when they do not.
void check_stl_head(std::string_view head, uint64_t size, const std::string& name);

Mesh read_stl(std::string_view bytes, const std::string& name, const ReadOptions& options = {});
std::string write_stl(const Mesh& mesh);

// The regular form of an ASCII STL facet (shared with core/layout/StlLayout.h): the
// lines "facet normal nx ny nz", "outer loop", "vertex x y z" per corner, "endloop" and
// "endfacet", each after its indentation and ended by `eol`.
struct StlStyles {
  layout::NumberStyle normals, positions;
  std::string_view indents[5] = {"  ", "    ", "      ", "    ", "  "};
  std::string_view eol = "\n";
};
struct StlNormals {
  const Column* column[3] = {nullptr, nullptr, nullptr};  // nx, ny, nz; absent reads as 0
};
// Throws what write_stl() throws for a mesh STL cannot hold.
void check_stl_writable(const Mesh& m);
void put_stl_facet(OutputBuffer& out, const Mesh& m, size_t f, const StlNormals& n, const StlStyles& s);
// The face columns nx, ny, nz of `m` (a mesh read from ASCII STL).
StlNormals stl_normals(const Mesh& m);

}  // namespace mvcs::core
