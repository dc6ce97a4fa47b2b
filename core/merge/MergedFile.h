// The merged mesh as a file: written in ours' layout (core/layout/AdaptLayout.h), so that
// the merge changes only the lines of elements the two sides' edits touched, and read
// back before it is returned.
//
// merged_file(merged, from_ours, ours, ours_layout) returns the merged file's bytes and the
// layout that gives them back for `merged` (write_mesh(merged, layout, LayoutFit::Own)
// == bytes), as extract_layout() would find it in those bytes. When ours' layout cannot be
// carried over (see adapt_layout) or the written bytes would not read back as `merged`,
// the file is the format's canonical form instead: never bytes that say another mesh.
// `merged` is MergeResult::mesh (or with_both_sides()' mesh) with its `from_ours`; `ours`
// is the mesh merge_meshes() took as ours, `ours_layout` its file's layout.
// Throws std::invalid_argument, as write_mesh() does, for a mesh the format cannot hold.
// Pure function, thread-safe.
#pragma once

#include <string>

#include "core/Mesh.h"
#include "core/layout/FileLayout.h"
#include "core/merge/MeshMerge.h"

namespace mvcs::core::merge {

struct MergedFile {
  std::string bytes;
  layout::FileLayout layout;
};

MergedFile merged_file(const Mesh& merged, const OursInMerged& from_ours, const Mesh& ours,
                       const layout::FileLayout& ours_layout);

}  // namespace mvcs::core::merge
