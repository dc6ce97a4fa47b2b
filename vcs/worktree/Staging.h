// Between the work tree and the index: whether a work file still matches its entry, and
// the entry (with its stored objects) for a file's current content.
#pragma once

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "vcs/store/FlatTree.h"
#include "vcs/store/Index.h"
#include "vcs/store/MeshChain.h"
#include "vcs/store/ObjectStore.h"
#include "vcs/worktree/WorkFile.h"

namespace mvcs::vcs {

enum class WorkState { Unchanged, Modified, Deleted };

// Whether a staged entry's stat data can no longer vouch for the file: it was staged
// within the timestamp granularity of the file's last modification.
bool racy(const IndexEntry& entry);

// Compares the work file at `path` with `entry`, trusting unchanged stat data unless the
// file may have changed within the timestamp's granularity of staging (racy). When the
// file had to be read, `*loaded` receives it. A mesh that no longer parses is Modified
// (and `*loaded` stays empty): only staging it is an error. `with_layout` as for
// read_work_file(). When a changed mesh is parsed for `*loaded`, the parse runs on a
// second thread and `while_parsing` (if set) on this one: the caller's chance to rebuild
// the version the file will be stored against (MeshChain keeps it for store()). An
// exception from `while_parsing` propagates after the parse has finished.
WorkState compare_work_file(const std::filesystem::path& work_tree, const std::string& path,
                            const IndexEntry& entry, std::optional<WorkFile>* loaded = nullptr,
                            bool with_layout = true, const std::function<void()>& while_parsing = {});

// For an entry that knows its file's bytes (entry.file): the same comparison by stat data
// and then the bytes' hash alone, never parsing. When the file had to be read, `*read`
// receives it unparsed (parse_work_mesh() parses it; a file whose size changed is not
// hashed: its `file` and `content` are zero ids): Modified, or Unchanged with stat
// data that no longer vouches for it (touched, or racy), whose entry the caller may then
// re-stamp with `read->stat`, taken before the bytes were read.
WorkState compare_work_bytes(const std::filesystem::path& work_tree, const std::string& path,
                             const IndexEntry& entry, std::optional<WorkFile>* read);

// A `while_parsing` for compare_work_file(): rebuilds the version stage_file() would store
// `path` against (its entry in `head`, when that is a mesh) into `chain`'s cache. Empty
// when there is none. The chain and `head` must outlive the returned function.
std::function<void()> rebuild_base(MeshChain& chain, const FlatTree& head, const std::string& path);

// The index entry for `file`, storing its blob or mesh delta. A mesh is stored as a delta
// against `head` (the path's entry in HEAD) when that is a mesh, and not stored again
// when its content equals `head`'s or `current`'s.
IndexEntry stage_file(ObjectStore& store, MeshChain& chain, const WorkFile& file,
                      const std::optional<FileEntry>& head, const std::optional<IndexEntry>& current);

}  // namespace mvcs::vcs
