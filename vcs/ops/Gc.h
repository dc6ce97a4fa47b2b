// `mvcs gc`: drop unreachable objects, refresh keyframes, pack the small objects and the
// reflogs (vcs/store/ObjectPack.h, RefLog::pack), recompress the rest, compact the store.
#pragma once

#include <cstdint>

#include "vcs/base/Progress.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

struct GcReport {
  size_t objects_kept = 0, objects_removed = 0;
  size_t keyframes_written = 0, keyframes_removed = 0;
  uint64_t bytes_before = 0, bytes_after = 0;  // stored object bytes (compressed)
  bool compacted = false;  // the store file was rewritten without free pages
};

// One write transaction, then (when no other process has the repository open) a
// compacting copy of the store. Refuses, changing nothing, when the repository has
// problems that fsck would report among reachable objects.
GcReport gc(Repository& repo, Progress* progress = nullptr);

}  // namespace mvcs::vcs
