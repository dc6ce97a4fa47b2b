// `mvcs fsck`: check everything the repository relies on.
//
// Decodes every reachable object and re-hashes its bytes, rebuilds every mesh version
// from its delta chain and compares it with the content id the delta, the trees and the
// index claim, checks every keyframe against the version it caches, and checks that
// every ref names an object of the right kind and every commit's paths can be checked out.
//
// A store damaged below the objects (LMDB's pages: a truncated or overwritten data.mdb)
// is a problem too, not a crash: the report then says "the store is damaged at the LMDB
// level" and how to recover (README, "When the store is damaged").
#pragma once

#include <string>
#include <vector>

#include "vcs/base/Progress.h"
#include "vcs/store/Backend.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct FsckReport {
  std::vector<std::string> problems;  // empty: the repository is sound
  size_t objects = 0, mesh_versions = 0, keyframes = 0, refs = 0;
  size_t dangling = 0;  // stored but unreachable (gc drops them); not a problem
};

FsckReport fsck(Repository& repo, Progress* progress = nullptr);

// The report for a store that failed below the objects (`e`, raised by the backend while
// opening or reading it): its one problem names the damage and the way to recover.
FsckReport damaged_store_report(const StorageError& e);

}  // namespace mvcs::vcs
