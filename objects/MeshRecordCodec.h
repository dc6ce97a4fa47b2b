// The byte form of a mesh's parts (docs/format.md, "Mesh records"), shared by whole
// snapshots and by the records a delta adds.
//
// A mesh is a header (everything but the four tables: schema, names, comments, layout,
// polylines, counts) plus four tables: vertices, texcoords, normals, faces. A block of
// table records is written columnar (all positions, then each column, ...) so that zstd
// sees like with like. Face index fields are delta-coded against the previous corner in
// the same block, so a block decodes only from its start.
//
// Readers append to a Mesh whose header has already been read (they need its schema) and
// raise CorruptObject on malformed bytes. Indices are not range-checked here: callers
// validate the finished mesh with core::mesh_problem().
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/Mesh.h"
#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/CornerCoding.h"

namespace mvcs::objects {

// What a header announces: table sizes, and which optional per-corner and per-face
// fields the face records carry (bits of MeshRecordCodec::Field).
struct TableCounts {
  uint64_t vertices = 0, texcoords = 0, normals = 0, faces = 0, corners = 0;
  uint8_t flags = 0;
  bool operator==(const TableCounts&) const = default;
};

class MeshRecordCodec {
 public:
  enum Field : uint8_t {
    kCornerTexcoords = 1, kCornerNormals = 2, kObjects = 4, kGroups = 8, kMaterials = 16,
    kSmoothing = 32,
  };
  // The fields `m`'s face records carry.
  static uint8_t fields_of(const core::Mesh& m);

  // Header: everything except table contents; `counts` are the table sizes it announces.
  static void write_header(ByteWriter& w, const core::Mesh& m);
  // Resets `m` to the header's schema with empty tables; returns the announced counts.
  static TableCounts read_header(ByteReader& r, core::Mesh& m);

  // Records of the given indices (all records in order when `which` is empty). Without
  // `positions` a vertex block holds its columns only (the positions are coded
  // elsewhere: objects/PositionPrediction.h), and the reader leaves them 0.
  static void write_vertices(ByteWriter& w, const core::Mesh& m, std::span<const uint32_t> which,
                             bool positions = true);
  // The vertex block's positions alone.
  static void write_positions(ByteWriter& w, const core::Mesh& m, std::span<const uint32_t> which);
  static void write_texcoords(ByteWriter& w, const core::Mesh& m, std::span<const uint32_t> which);
  static void write_normals(ByteWriter& w, const core::Mesh& m, std::span<const uint32_t> which);
  // Face records carry the fields in `fields`; a field absent from `m` is written as none.
  // Corner vertices are coded as `coding` says (objects/CornerCoding.h); the reader must
  // be told the same.
  static void write_faces(ByteWriter& w, const core::Mesh& m, std::span<const uint32_t> which,
                          uint8_t fields, CornerCoding coding = CornerCoding::Delta);

  // Append `n` records to `m`; `corner_limit` bounds the corners a face block may claim.
  static void read_vertices(ByteReader& r, core::Mesh& m, size_t n, bool positions = true);
  static void read_texcoords(ByteReader& r, core::Mesh& m, size_t n);
  static void read_normals(ByteReader& r, core::Mesh& m, size_t n);
  static void read_faces(ByteReader& r, core::Mesh& m, size_t n, const TableCounts& layout,
                         CornerCoding coding = CornerCoding::Delta);
};

}  // namespace mvcs::objects
