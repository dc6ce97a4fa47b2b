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

#include <string>
#include <vector>

#include "core/Mesh.h"
#include "objects/RecordKey.h"

namespace mvcs::objects {

using FaceHash = std::array<uint8_t, 16>;

// The record of face f.
std::string face_record(const core::Mesh& m, size_t f);

// Keys of every face's record, in face order.
std::vector<RecordKey> face_keys(const core::Mesh& m);
// The key of one record: face f, vertex v, texcoord or normal entry i.
RecordKey face_key(const core::Mesh& m, size_t f);
RecordKey vertex_key(const core::Mesh& m, size_t v);
RecordKey texcoord_key(const core::Mesh& m, size_t i);
RecordKey normal_key(const core::Mesh& m, size_t i);

// Direct checks that records are equal, cheaper than their keys, for match_records():
// yes only for equal records. Faces are compared corner by corner as stored (a rotated
// copy says no).
bool same_face_as_stored(const core::Mesh& a, size_t fa, const core::Mesh& b, size_t fb);
bool same_vertex_record(const core::Mesh& a, size_t va, const core::Mesh& b, size_t vb);
bool same_texcoord_entry(const core::Mesh& a, size_t ia, const core::Mesh& b, size_t ib);
bool same_normal_entry(const core::Mesh& a, size_t ia, const core::Mesh& b, size_t ib);
// Keys of every vertex's record (position bits, then vertex column values).
std::vector<RecordKey> vertex_keys(const core::Mesh& m);
// Keys of every texcoord / normal pool entry (the value bits).
std::vector<RecordKey> texcoord_keys(const core::Mesh& m);
std::vector<RecordKey> normal_keys(const core::Mesh& m);

// The first corner of face f in canonical order (0 <= result < face_size(f)).
uint32_t canonical_rotation(const core::Mesh& m, size_t f);

// The first 16 bytes of SHA-256 of a face record: a face's published identity.
FaceHash face_hash(std::string_view face_record);

}  // namespace mvcs::objects
