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
// Errors raise StorageError with LMDB's message.
#pragma once

#include <filesystem>
#include <memory>

#include "vcs/store/Backend.h"

namespace mvcs::vcs {

class LmdbBackend : public Backend {
 public:
  // Address space, not memory: the map doubles whenever it fills.
  static constexpr size_t kDefaultMap = size_t(64) << 20;
  // Opens (creating if `create`) the environment in `dir`. The map starts at
  // `initial_map` bytes (or twice the file) and doubles whenever it fills; tests pass a
  // tiny one to make transactions grow it.
  static std::unique_ptr<LmdbBackend> open(const std::filesystem::path& dir, bool create,
                                           size_t initial_map = kDefaultMap);
  // For salvaging a damaged store: copies `source`'s data.mdb into `scratch` (created),
  // zero-fills the copy to the length its pages need (so a truncated store's missing
  // pages read as zeros, which LMDB reports as damage, rather than raising SIGBUS), and
  // opens the copy. `source` is only read.
  static std::unique_ptr<LmdbBackend> open_salvage_copy(const std::filesystem::path& source,
                                                        const std::filesystem::path& scratch);
  ~LmdbBackend() override;
  std::unique_ptr<Transaction> begin(bool write) override;
  // Every open holds a shared lock on DIR/open.lock; compaction needs it exclusively.
  bool compact() override;

  struct Env;  // implementation detail, shared with transactions

 private:
  explicit LmdbBackend(std::shared_ptr<Env> env) : env_(std::move(env)) {}
  int rewrite_dense(const std::filesystem::path& target);
  std::shared_ptr<Env> env_;
};

}  // namespace mvcs::vcs
