// One version of a mesh as a change against its base version (docs/format.md, "Mesh delta").
//
// The change follows the thesis's rule (ch. 3.4.1): a child face whose record (see
// objects/MeshRecords.h) equals a parent face's is unchanged; the parent's other faces
// are deleted, the child's other faces are added. The delta also carries whatever
// rebuilds the child exactly: runs that copy parent vertices, texcoords, normals and
// faces in order, the records the child adds, the child's header, and "overrides" for
// the rare unchanged face whose corners are written differently (another rotation, or a
// different one of two identical vertices). Its size follows the change, not the mesh.
#pragma once

#include <cstdint>
#include <optional>
#include <utility>
#include <string>
#include <string_view>
#include <vector>

#include "core/Mesh.h"
#include "core/layout/FileLayout.h"
#include "objects/CornerCoding.h"
#include "objects/MeshRecordCodec.h"
#include "objects/ObjectId.h"

namespace mvcs::objects {

// `length` child records: copied from parent [parent_start, parent_start+length), or,
// when `added`, taken in order from the delta's new records.
struct Run {
  uint32_t length = 0;
  bool added = false;
  uint32_t parent_start = 0;
  bool operator==(const Run&) const = default;
};

// How a delta gives the file's layout (core/layout/FileLayout.h): the canonical writer's
// (a delta written before layouts existed, or a file the canonical writer reproduces),
// the base version's (resolved along the chain), or its own.
enum class LayoutRef : uint8_t { Canonical = 0, SameAsBase = 1, Explicit = 2 };

struct MeshDelta {
  std::optional<ObjectId> base;  // the base version's delta object; none for a first version
  ObjectId result;               // content id of the mesh this delta produces
  uint64_t depth = 1;            // versions in the chain up to and including this one
  uint64_t faces_added = 0;      // child faces with no equal parent face
  uint64_t faces_deleted = 0;    // parent faces with no equal child face
  TableCounts parent;            // table sizes the base mesh must have
  uint8_t child_fields = 0;      // MeshRecordCodec::Field bits of the child's faces
  // The child's header (schema, names, comments, ...) and its new records: new vertices,
  // texcoords and normals in child order; new faces in child order, then the override
  // faces. Face indices in `added` are child indices.
  core::Mesh added;
  std::vector<Run> vertex_runs, texcoord_runs, normal_runs, face_runs;
  std::vector<uint32_t> override_faces;  // child face indices, increasing
  LayoutRef layout_ref = LayoutRef::Canonical;
  core::layout::FileLayout layout;       // for LayoutRef::Explicit

  bool operator==(const MeshDelta&) const = default;
};

// The delta from `parent` (nullptr: the empty mesh) to `child`.
MeshDelta compute_delta(const core::Mesh* parent, const core::Mesh& child,
                        std::optional<ObjectId> base, uint64_t base_depth);

// Rebuilds the child. Throws CorruptObject when the delta does not fit `parent`. (A chain
// of deltas is rebuilt in one pass by objects/DeltaChain.h.)
core::Mesh apply_delta(const core::Mesh* parent, const MeshDelta& delta);

// Records a run list covers in all, and those it takes from the delta's new records.
size_t runs_total(const std::vector<Run>& runs);
size_t runs_added(const std::vector<Run>& runs);

std::string encode_delta(const MeshDelta& delta);
MeshDelta decode_delta(std::string_view bytes);  // throws CorruptObject

// The fixed prefix of a delta, read without decoding its records.
struct DeltaSummary {
  std::optional<ObjectId> base;
  ObjectId result;
  uint64_t depth = 0, faces_added = 0, faces_deleted = 0;
  TableCounts parent;
  CornerCoding corner_coding = CornerCoding::Delta;  // of its new faces' corner vertices
  bool predicted_positions = false;  // its new vertices' positions are predicted (no base)
};
DeltaSummary read_delta_summary(std::string_view bytes);  // throws CorruptObject

// The delta's layout reference and, for LayoutRef::Explicit, its layout, read without
// decoding its records. Throws CorruptObject.
std::pair<LayoutRef, core::layout::FileLayout> read_delta_layout(std::string_view bytes);

// The thesis's view: child faces added and parent faces deleted, as increasing indices.
std::vector<uint32_t> added_faces(const MeshDelta& delta);
std::vector<uint32_t> deleted_faces(const MeshDelta& delta);

}  // namespace mvcs::objects
