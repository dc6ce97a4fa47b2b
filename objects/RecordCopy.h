// Copying table records from one mesh to another: what building a version from its base
// and a delta's new records is made of (objects/MeshDelta, objects/DeltaChain).
//
// Callers own both meshes; nothing here keeps a reference. Errors are CorruptObject.
#pragma once

#include <cstdint>
#include <vector>

#include "core/Mesh.h"
#include "objects/MeshDelta.h"

namespace mvcs::objects {

// Everything of `m` but its tables, with empty tables of the same schema.
core::Mesh header_of(const core::Mesh& m);

// Whether two column lists have the same names, types and list shapes.
bool same_schema(const std::vector<core::Column>& a, const std::vector<core::Column>& b);

// parent index -> child index for the records `runs` copy (the first copy wins; kNone
// for a record no run copies).
std::vector<uint32_t> parent_to_child(const std::vector<Run>& runs, size_t parent_count);

// How copied faces' indices reach the destination. A null map is the identity; an index
// past a map's end maps to kNone.
struct FaceMaps {
  const std::vector<uint32_t>* vertices = nullptr;
  const std::vector<uint32_t>* texcoords = nullptr;
  const std::vector<uint32_t>* normals = nullptr;
  const std::vector<uint32_t>* names = nullptr;
  // MeshRecordCodec fields taken from the source; the others are written as absent, as
  // if the source had not carried them.
  uint8_t source_fields = 0xFF;
  // A vertex the map drops is written as kNone instead of failing (for faces that are
  // copied again later, where such a face must not survive).
  bool keep_dropped = false;
};

// Appends faces [first, first+count) of `src` to `dst`, translating indices by `maps`;
// `fields` are dst's. Array by array, so long copy runs cost little more than memcpy.
// Throws CorruptObject for a vertex the map drops (unless maps.keep_dropped).
void append_faces(core::Mesh& dst, const core::Mesh& src, uint32_t first, uint32_t count, const FaceMaps& maps,
                  uint8_t fields);

// Appends vertices [first, first+count) of `src` (positions and columns) to `dst`, whose
// vertex schema must be src's.
void append_vertices(core::Mesh& dst, const core::Mesh& src, size_t first, size_t count);

}  // namespace mvcs::objects
