// The vertex indices of a block of face corners as bytes (docs/format.md, "Corner
// vertices"): the largest part of a dense mesh's stored form.
//
// Two codings. Delta (snapshots, and deltas written before corner windows existed):
// each index as an svarint of its difference from the previous corner's; frozen, as
// snapshots define content ids. Window (mesh deltas): the writer picks one of three
// modes by an entropy estimate of what zstd will see and writes it first:
//   0  the Delta coding;
//   1  a symbol byte per corner, then the escapes: 0 "the next new vertex" (one more than
//      the largest index so far), 1..64 "the vertex of the corner that many back",
//      65 an escape, whose svarint is the difference from the previous corner's index;
//   2  as 1, with escapes relative to the next new vertex.
// Real meshes list faces near the faces they share vertices with, so most corners are a
// short symbol; the Delta coding spends two or three bytes on each.
//
// Readers raise CorruptObject (through ByteReader) on malformed bytes; indices are only
// checked to fit below kNone here (callers run core::mesh_problem()). Pure functions.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"

namespace mvcs::objects {

enum class CornerCoding : uint8_t { Delta = 0, Window = 1 };

void write_corner_vertices(ByteWriter& w, std::span<const uint32_t> corners, CornerCoding coding);

// Appends `n` corner vertices to `out`.
void read_corner_vertices(ByteReader& r, size_t n, CornerCoding coding, std::vector<uint32_t>& out);

}  // namespace mvcs::objects
