// `mvcs merge --image`: the three-way picture (core/render/ThreeWayPicture.h) of a mesh a
// merge changed on both sides: base, ours, theirs and the merged result, each side's
// edits in its colour, conflicts yellow, titled with the path, the base's id and both
// sides' ids and subjects.
#pragma once

#include <optional>
#include <string>

#include "core/render/Image.h"
#include "core/render/Renderer.h"
#include "vcs/ops/Merge.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct MergeImage {
  core::render::Image image;
  std::string path;  // the mesh pictured
  std::vector<std::string> others;  // other meshes merged on both sides, not pictured
};

// The picture for `result` (what merge() returned, Kind Merged or Conflicted), of the
// mesh at `path` or else the first path merged on both sides. The three versions are
// read from the merge base, ORIG_HEAD and the merged commit (following renames) and
// merged again with `options` (so conflicts show as the merge left them: ours' side, or
// the -X side). Raises Error(NotFound) when no mesh was merged on both sides (a
// fast-forward, or only one-sided changes) or `path` is not one; RenderError as
// render() does.
MergeImage merge_image(Repository& repo, const MergeResult& result, const std::optional<std::string>& path,
                       const MergeOptions& options, const core::render::RenderOptions& render);

}  // namespace mvcs::vcs
