// What changed at one path between two file sets, with face counts by exact identity.
//
// For meshes the counts are the thesis's delta rule: faces of the new version with no
// identical face in the old one ("replaced or added") and the reverse ("removed"). They
// come straight from the stored delta when it was made against the old version, and are
// computed from the two meshes otherwise. No matching is done: a moved vertex replaces
// the faces around it (`mvcs diff` gives the matched view).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vcs/store/FlatTree.h"
#include "vcs/store/MeshChain.h"

namespace mvcs::vcs {

// How two versions of a file whose mesh did not change differ: the vertices (or only the
// faces) in another order (the same faces by exact identity, the same vertex positions),
// or every table the same in the same order, the file spelled differently (numbers,
// comments, headers, line endings).
enum class SameMesh : uint8_t { No, VertexOrder, FaceOrder, FormattingOnly };
// SameMesh::No when the meshes differ in anything else. Costs a face delta when the
// tables differ.
SameMesh same_mesh_kind(const core::Mesh& a, const core::Mesh& b);

struct PathChange {
  enum class Kind { Added, Deleted, Modified, Renamed };
  std::string path;
  std::string from;  // Renamed: the path it had (old_entry is that path's entry)
  Kind kind = Kind::Modified;
  std::optional<FileEntry> old_entry, new_entry;
  bool mesh = false;                   // either side is a mesh
  uint64_t faces_added = 0;            // meshes: replaced or added faces
  uint64_t faces_deleted = 0;          // meshes: removed faces
  std::string unreadable;              // status: why the work file does not parse, if so
  SameMesh same_mesh = SameMesh::No;   // status: a modified file that is the same mesh
};

// The change from `old_entry` to `new_entry` (at least one present, and different).
PathChange compare_entries(MeshChain& chain, const std::string& path, const std::optional<FileEntry>& old_entry,
                           const std::optional<FileEntry>& new_entry);

// The changes from `a` to `b`, in path order. A path added in `b` that was renamed from
// one deleted there (vcs/history/RenameDetection.h) is one Renamed change, at the new path.
std::vector<PathChange> compare_trees(MeshChain& chain, const FlatTree& a, const FlatTree& b);

// The face count of a stored mesh version, from its delta's prefix.
uint64_t stored_face_count(const ObjectStore& store, const objects::ObjectId& delta);

}  // namespace mvcs::vcs
