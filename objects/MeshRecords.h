// Exact identity of a mesh's elements, as byte records (docs/format.md, "Face identity").
//
// A face's record covers the IEEE bits of its corners' positions and vertex attributes,
// its per-corner texcoord and normal values, its own attributes, and its object, group,
// material and smoothing state by name, with the corners rotated to a canonical start:
// the rotation whose sequence of corner records is lexicographically least. Winding is
// not canonicalised: a flipped face is a different face. Indices never enter a record,
// so identical faces are equal however the arrays around them were reordered.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "core/Mesh.h"
#include "objects/RecordTable.h"

namespace mvcs::objects {

using FaceHash = std::array<uint8_t, 16>;

// One record per face, in face order.
RecordTable face_records(const core::Mesh& m);
// One record per vertex: position bits and vertex column values.
RecordTable vertex_records(const core::Mesh& m);
// One record per texcoord / normal pool entry: the value bits.
RecordTable texcoord_records(const core::Mesh& m);
RecordTable normal_records(const core::Mesh& m);

// The first corner of face f in canonical order (0 <= result < face_size(f)).
uint32_t canonical_rotation(const core::Mesh& m, size_t f);

// The first 16 bytes of SHA-256 of a face record: a face's published identity.
FaceHash face_hash(std::string_view face_record);

}  // namespace mvcs::objects
