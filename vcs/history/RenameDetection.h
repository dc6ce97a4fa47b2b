// Finding where a path came from when a commit created it: the rename rule of
// `log --follow` and `blame`.
//
// A path that a commit adds was renamed from a path the commit deletes when their
// contents are identical (same content id), or, for two meshes, when at least
// `min_shared` of the larger one's faces are shared by exact identity (face keys,
// objects/MeshRecords.h, counted as multisets): the thesis's face identity, not a diff.
// Identical content wins over shared faces; among meshes the highest fraction wins.
#pragma once

#include <optional>
#include <string>

#include "vcs/store/FlatTree.h"
#include "vcs/store/MeshChain.h"

namespace mvcs::vcs {

struct RenameOptions {
  double min_shared = 0.5;  // fraction of faces shared, of the larger mesh
};

// The path of `parent` that `path` (present in `child`, absent from `parent`) was renamed
// from, if any. Only paths absent from `child` are candidates.
std::optional<std::string> rename_source(MeshChain& chain, const FlatTree& parent, const FlatTree& child,
                                         const std::string& path, const RenameOptions& options = {});

// The fraction of faces two meshes share by exact identity, of the larger one's count.
double shared_face_fraction(const core::Mesh& a, const core::Mesh& b);

}  // namespace mvcs::vcs
