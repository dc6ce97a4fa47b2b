// Writing one stored file into the work tree, and the index entry that then describes it.
#pragma once

#include <string>

#include "vcs/store/FlatTree.h"
#include "vcs/store/Index.h"
#include "vcs/store/MeshChain.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

// Writes `f` (a blob, or a mesh rebuilt from its delta chain) to `path` atomically and
// returns its index entry with fresh stat data. Callers check every path for symlinked
// directories (check_no_symlink_parents) before writing the first one. Raises
// Error(WouldOverwrite) when a directory is in the way, Error(Io) when writing fails.
IndexEntry write_work_entry(Repository& repo, ObjectStore& store, MeshChain& chain, const std::string& path,
                            const FileEntry& f);

// The index entry for a stored file, without stat data (so the next status re-reads it).
IndexEntry entry_without_stat(const FileEntry& f);

}  // namespace mvcs::vcs
