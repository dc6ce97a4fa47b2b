// The narrow storage interface (cf. libgit2's git_odb_backend): tables of bytes by key.
//
// A backend knows nothing of hashing, compression or object kinds; vcs::ObjectStore does
// that on top. Every read and write happens inside a Transaction. A write transaction
// is exclusive across processes and either commits whole or leaves nothing behind.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mvcs::vcs {

enum class Table : uint8_t {
  Objects = 0,    // object id (32 raw bytes) -> stored object bytes
  Refs = 1,       // ref name ("HEAD", "refs/heads/main") -> ref value
  Index = 2,      // work-tree path -> staged entry
  Keyframes = 3,  // mesh delta id -> id of an object caching the mesh it produces
  State = 4,      // small named values (e.g. MERGE_HEAD, ORIG_HEAD)
  RefLogs = 5,    // each logged ref's past values (vcs/store/RefLog.h)
  Packs = 6,      // gc's blocks of small objects and their index (vcs/store/ObjectPack.h)
};
inline constexpr int kTableCount = 7;

class Transaction {
 public:
  virtual ~Transaction() = default;
  virtual std::optional<std::string> get(Table t, std::string_view key) = 0;
  virtual bool contains(Table t, std::string_view key) = 0;
  // Write transactions only.
  virtual void put(Table t, std::string_view key, std::string_view value) = 0;
  virtual void erase(Table t, std::string_view key) = 0;
  // Visits keys starting with `prefix` in key order until `visit` returns false.
  virtual void scan(Table t, std::string_view prefix,
                    const std::function<bool(std::string_view key, std::string_view value)>& visit) = 0;
  // Makes a write transaction durable. Without commit(), destruction discards it.
  virtual void commit() = 0;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual std::unique_ptr<Transaction> begin(bool write) = 0;
  // Rewrites the storage without free space, if the backend can and no other process
  // has it open. Returns whether it did.
  virtual bool compact() { return false; }
};

// What a backend raises when storage itself fails (I/O, full disk, locked, corrupt).
class StorageError : public std::runtime_error {
 public:
  explicit StorageError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace mvcs::vcs
