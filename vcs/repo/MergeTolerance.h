// The attribute tolerance (core/matching/ElementChange.h) of merges and of the diff's
// region count, from the repository's config: merge.normalTolerance and
// merge.uvTolerance, absolute per component; a key not set keeps MergeOptions' default
// (normals 1e-3, texcoords 1e-5).
#pragma once

#include <filesystem>

#include "core/matching/ElementChange.h"
#include "vcs/repo/Config.h"

namespace mvcs::vcs {

// Raises Error(BadInput) naming the config file and key for a value that is not a finite
// number >= 0.
core::matching::AttributeTolerance merge_tolerance(const Config& config);

// The same for the mvcs repository containing `start` (its config file only; the store is
// not opened), or the defaults when there is none (a git work tree, no repository).
core::matching::AttributeTolerance merge_tolerance_at(const std::filesystem::path& start);

}  // namespace mvcs::vcs
