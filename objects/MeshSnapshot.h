// A whole mesh as one object (docs/format.md, "Mesh snapshot").
//
// The snapshot bytes are canonical: equal meshes (core::Mesh::operator==) encode to equal
// bytes, so the snapshot's object id is the mesh's content id. Trees record that id for
// every mesh, and `status` compares work files by it, whether or not a snapshot object is
// ever stored (snapshots are stored only as keyframes).
#pragma once

#include <string>
#include <string_view>

#include "core/Mesh.h"
#include "objects/ObjectId.h"

namespace mvcs::objects {

std::string encode_snapshot(const core::Mesh& mesh);

// Throws CorruptObject when the bytes are malformed or describe an invalid mesh.
core::Mesh decode_snapshot(std::string_view bytes);

// hash_object(MeshSnapshot, encode_snapshot(mesh)).
ObjectId mesh_content_id(const core::Mesh& mesh);

}  // namespace mvcs::objects
