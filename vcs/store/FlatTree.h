// A commit's whole tree as one map from repo path to file entry, and back.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <unordered_map>

#include "objects/ObjectId.h"
#include "objects/Tree.h"
#include "vcs/store/Index.h"
#include "vcs/store/ObjectStore.h"

namespace mvcs::vcs {

struct FileEntry {
  objects::EntryKind kind = objects::EntryKind::Blob;  // Blob or Mesh, never Tree
  bool executable = false;
  objects::ObjectId id;
  objects::ObjectId content;
  bool operator==(const FileEntry&) const = default;
};

using FlatTree = std::map<std::string, FileEntry>;

// The entry at `path`, if any.
std::optional<FileEntry> find_file(const FlatTree& files, const std::string& path);

// An index entry's file: what a tree would record, without the stat data.
FileEntry file_entry(const IndexEntry& e);
// The staged files (Index::all()) as a tree would record them.
FlatTree staged_files(const std::map<std::string, IndexEntry>& index);

// Reads a tree and all its subtrees. Raises Error(MissingObject) / CorruptObject, also
// for a path longer than objects::kMaxPathBytes.
FlatTree read_flat_tree(const ObjectStore& store, const objects::ObjectId& tree);
// The files of a commit (empty for nullopt, an unborn branch).
FlatTree read_commit_files(const ObjectStore& store, const std::optional<objects::ObjectId>& commit);
// The length in bytes of the longest path below `tree` (entry names joined by '/'; 0 for
// an empty tree), remembering each tree's in `known` across calls. Raises CorruptObject
// when a path, after `prefix` bytes in front of it, would pass objects::kMaxPathBytes:
// so a tree nested thousands deep costs no more than that many bytes of recursion.
using PathLengths = std::unordered_map<objects::ObjectId, size_t, objects::ObjectIdHash>;
size_t longest_path(const ObjectStore& store, const objects::ObjectId& tree, PathLengths& known, size_t prefix = 0);
// Writes the nested trees for `files` and returns the root tree's id.
objects::ObjectId write_flat_tree(ObjectStore& store, const FlatTree& files);

}  // namespace mvcs::vcs
