// Undoing one version's face change on a later version of the same mesh (`mvcs revert`).
//
// The change from `parent` to `child` is the thesis's delta: child faces with no identical
// parent face were added, parent faces with no identical child face were deleted (by face
// identity, objects/MeshRecords.h, as multisets). Inverting it on `current` removes the
// faces it added and puts back the faces it deleted, with their vertices (an identical
// vertex of `current` is reused, so restored faces reconnect), texcoords, normals,
// attributes and grouping. Vertices only the removed faces used go with them. Restored
// faces come after the kept ones, in the parent's order; current's vertices keep their
// order, new ones follow. Faces it deleted that `current` already has again are not added
// twice. The result is in the form reading its file gives (core/geometry/MeshBuilder.h),
// so it is what a checkout writes and a later parse reads.
#pragma once

#include <optional>
#include <string>

#include "core/Mesh.h"

namespace mvcs::vcs {

struct InvertResult {
  std::optional<core::Mesh> mesh;  // nullopt: the inversion does not apply
  std::string why;                 // then: what is in the way, for the user
  size_t faces_removed = 0, faces_restored = 0;
};

// `path` names the file in messages.
InvertResult invert_change(const core::Mesh& parent, const core::Mesh& child, const core::Mesh& current,
                           const std::string& path);

}  // namespace mvcs::vcs
