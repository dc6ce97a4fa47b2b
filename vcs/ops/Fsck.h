// `mvcs fsck`: check everything the repository relies on.
//
// Decodes every reachable object and re-hashes its bytes, rebuilds every mesh version
// from its delta chain and compares it with the content id the delta, the trees and the
// index claim, checks every keyframe against the version it caches, and checks that
// every ref names an object of the right kind.
#pragma once

#include <string>
#include <vector>

#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct FsckReport {
  std::vector<std::string> problems;  // empty: the repository is sound
  size_t objects = 0, mesh_versions = 0, keyframes = 0, refs = 0;
  size_t dangling = 0;  // stored but unreachable (gc drops them); not a problem
};

FsckReport fsck(Repository& repo, Progress* progress = nullptr);

}  // namespace mvcs::vcs
