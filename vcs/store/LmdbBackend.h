// Backend on LMDB: one environment (data.mdb + lock.mdb in a directory) whose main
// database holds every Table, keys prefixed by the table's byte.
//
// - Durable: default LMDB flags, every write transaction is synced on commit.
// - Write transactions hold a writer lock (DIR/write.lock, then LMDB's own) from begin()
//   to commit or destruction, so writers in different processes, or threads, run one
//   after the other and each sees the last.
// - The map grows: on MDB_MAP_FULL the transaction is replayed in a map twice the size,
//   so there is no fixed ceiling. The writer lock is kept across the replay: no other
//   writer commits between what the transaction read and what it writes, and nothing a
//   committed transaction wrote is ever overwritten by a replay. Stale reader slots of
//   dead processes are cleared at open.
// - Reader slots: every live read transaction of every process holds one slot of the
//   table in lock.mdb (64 bytes each). The table's size is set by the process that opens
//   the environment while no other process has it open (that one creates or resizes
//   lock.mdb); every later opener adopts it, whatever it asked for (LMDB's rule: a lock
//   table in use cannot be resized). A transaction that finds every slot taken waits for
//   one (LmdbOptions::reader_wait) instead of failing.
// Errors raise StorageError with LMDB's message.
#pragma once

#include <chrono>
#include <filesystem>
#include <memory>

#include "vcs/store/Backend.h"

namespace mvcs::vcs {

// LMDB's default: a work-tree command holds a reader or two; 126 slots leave room for many
// commands at once, and the table is about 8 KB.
inline constexpr unsigned kWorkTreeReaders = 126;
// A server runs one process per client (`mvcs daemon` up to 256 at once, `mvcs serve` one
// per ssh connection), each with about one reader: the table is about 32 KB.
inline constexpr unsigned kServerReaders = 512;

// How a process opens the store. The caller states its policy; the library reads no
// environment.
struct LmdbOptions {
  // Address space, not memory: the map starts here (or at twice the file) and doubles
  // whenever it fills; tests pass a tiny one to make transactions grow it.
  size_t initial_map = size_t(64) << 20;
  // Reader slots asked for when this process sizes the lock table (see above).
  unsigned max_readers = kWorkTreeReaders;
  // How long a read transaction waits for a free slot before StorageError.
  std::chrono::milliseconds reader_wait{60000};
};

class LmdbBackend : public Backend {
 public:
  // Opens (creating if `create`) the environment in `dir` as `options` say.
  static std::unique_ptr<LmdbBackend> open(const std::filesystem::path& dir, bool create,
                                           const LmdbOptions& options = {});
  // For salvaging a damaged store: copies `source`'s data.mdb into `scratch` (created),
  // zero-fills the copy to the length its pages need (so a truncated store's missing
  // pages read as zeros, which LMDB reports as damage, rather than raising SIGBUS), and
  // opens the copy. `source` is only read.
  static std::unique_ptr<LmdbBackend> open_salvage_copy(const std::filesystem::path& source,
                                                        const std::filesystem::path& scratch);
  ~LmdbBackend() override;
  std::unique_ptr<Transaction> begin(bool write) override;
  // Every open holds a shared lock on DIR/open.lock; compaction needs it exclusively.
  // Compaction also recreates lock.mdb at this process's max_readers, so a table a
  // server enlarged shrinks back (nothing in it outlives the processes using it).
  bool compact() override;
  // The reader slots of the lock table in use (what the first opener asked for).
  unsigned max_readers() const;

  struct Env;  // implementation detail, shared with transactions

 private:
  explicit LmdbBackend(std::shared_ptr<Env> env) : env_(std::move(env)) {}
  int rewrite_dense(const std::filesystem::path& target);
  std::shared_ptr<Env> env_;
};

}  // namespace mvcs::vcs
