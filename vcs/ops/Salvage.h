// `mvcs salvage DEST`: copy what is still readable out of a damaged store.
//
// Works on a copy of the store (the damaged one is only read): a truncated file's
// missing pages read as zeros there, so every kind of damage surfaces as an error LMDB
// reports, never as SIGBUS. Walks from every ref it can read, reads each object in turn
// (a failure costs that object only: a fresh read transaction follows it), re-hashes it,
// and copies the sound ones into a new bare repository at DEST. A ref is restored only
// when everything it reaches was copied, so DEST passes fsck; the others are listed.
// Keyframes are a cache and are not copied (`mvcs gc` in DEST places them again).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "vcs/base/Progress.h"

namespace mvcs::vcs {

struct SalvageResult {
  size_t objects_copied = 0;
  std::vector<std::string> unreadable;    // "object ID (referenced by WHO): why"
  std::vector<std::string> refs_restored;  // full names
  std::vector<std::string> refs_lost;      // "NAME: why"
  bool lost() const { return !unreadable.empty() || !refs_lost.empty(); }
};

// `store`: a store directory (Repository::find_store). Raises Error(AlreadyExists) when
// DEST exists, StorageError when the store cannot be opened even as a copy.
SalvageResult salvage(const std::filesystem::path& store, const std::filesystem::path& dest,
                      Progress* progress = nullptr);

}  // namespace mvcs::vcs
