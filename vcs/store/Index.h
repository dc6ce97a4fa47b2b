// The staging area: path -> staged entry, in the store's Index table, so staging moves
// atomically with commits and checkouts.
//
// An entry keeps the file's stat data from when it was staged; a work file whose size,
// mtime and inode still match is taken as unchanged without being read (git's racy-clean
// rule applies: a file modified in the same second as its staging is always re-read).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>

#include "objects/ObjectId.h"
#include "objects/Tree.h"
#include "vcs/store/Backend.h"

namespace mvcs::vcs {

struct FileStat {
  uint64_t size = 0;
  int64_t mtime_ns = 0;
  uint64_t inode = 0;
  bool operator==(const FileStat&) const = default;
};

struct IndexEntry {
  objects::EntryKind kind = objects::EntryKind::Blob;  // Blob or Mesh
  bool executable = false;
  objects::ObjectId id;       // blob or mesh delta
  objects::ObjectId content;  // mesh content id; == id for blobs
  // The blob id of the file's bytes when they were staged or written (nullopt: unknown,
  // as in entries of format 1), so that a racy file is re-hashed, not re-parsed.
  std::optional<objects::ObjectId> file;
  FileStat stat;              // zero when unknown (forces a re-read)
  int64_t staged_ns = 0;      // when the entry was written, for the racy-clean rule
};

std::string encode_index_entry(const IndexEntry& e);
IndexEntry decode_index_entry(std::string_view bytes);  // throws CorruptObject

class Index {
 public:
  explicit Index(Transaction& txn) : txn_(txn) {}
  std::optional<IndexEntry> get(std::string_view path) const;
  void put(std::string_view path, const IndexEntry& e);
  void remove(std::string_view path);
  std::map<std::string, IndexEntry> all() const;
  void clear();

 private:
  Transaction& txn_;
};

}  // namespace mvcs::vcs
