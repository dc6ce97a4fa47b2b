// A repository: its work tree, its .mvcs directory, its configuration and its store.
//
// Layout: WORK/.mvcs/config (format version, settings) and the LMDB store beside it
// (WORK/.mvcs/data.mdb, lock.mdb, open.lock). A bare repository is that directory alone,
// marked by core.bare = true in its config.
// A repository is opened once per command and passed explicitly (no global state).
// Every mutating operation runs in one write transaction from begin(true).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "objects/Signature.h"

#include "vcs/store/Backend.h"
#include "vcs/store/LmdbBackend.h"
#include "vcs/repo/Config.h"
#include "vcs/store/StoreSettings.h"

namespace mvcs::vcs {

// 3: gc's packs (Table::Packs, packed reflog entries); 2: file layouts. docs/format.md.
inline constexpr int kFormatVersion = 3;

class Repository {
 public:
  // Creates DIR/.mvcs with branch `main` unborn. Raises Error(AlreadyExists).
  static Repository init(const std::filesystem::path& dir);
  // Finds the repository containing `start` (searching upward). Raises
  // Error(NotARepository), or Error(UnsupportedFormat) for a newer format version.
  // `store` says how the store is opened: a work-tree command keeps the defaults, a
  // server asks for kServerReaders.
  static Repository open(const std::filesystem::path& start, const LmdbOptions& store = {});
  // The store directory (WORK/.mvcs, or a bare repository's directory) of the repository
  // containing `start`, found as open() finds it but without opening the store (for
  // commands that must reach a store too damaged to open). Raises Error(NotARepository).
  static std::filesystem::path find_store(const std::filesystem::path& start);
  // A bare repository: DIR itself holds config (core.bare = true) and the store, and
  // there is no work tree (work_tree() is DIR; commands that need one refuse).
  static Repository init_bare(const std::filesystem::path& dir);
  // The repository at exactly `dir` (its work tree, or a bare repository's directory),
  // without searching upward: what a server opens for a path it was given.
  static Repository open_at(const std::filesystem::path& dir, const LmdbOptions& store = {});
  // A repository whose store lives in memory (MemoryBackend) over `work_tree`; the same
  // operations work on it, for tests. Its config is not persisted.
  static Repository in_memory(const std::filesystem::path& work_tree);

  const std::filesystem::path& work_tree() const { return work_tree_; }
  const std::filesystem::path& dir() const { return dir_; }
  bool bare() const { return bare_; }
  Config& config() { return config_; }
  const StoreSettings& settings() const { return settings_; }
  // The format version the repository's config states (kFormatVersion for new ones).
  int format_version() const { return format_version_; }
  // Records kFormatVersion in the config of an older repository before anything of the
  // newer format is written to it (docs/format.md). Raises Error(Io).
  void record_format_version();
  // Re-reads the settings from config() after it was changed in memory.
  void apply_config() { read_settings(); }
  Backend& backend() { return *backend_; }
  // Who moves refs in this session: the identity and time written into reflog entries
  // (vcs/store/RefLog.h). The commands layer sets it for a repository with a work tree,
  // as git logs ref updates there (core.logAllRefUpdates); unset, nothing is logged.
  void set_ref_mover(objects::Signature who) { mover_ = std::move(who); }
  const objects::Signature* ref_mover() const { return mover_ ? &*mover_ : nullptr; }
  std::unique_ptr<Transaction> begin(bool write) { return backend_->begin(write); }

 private:
  Repository(std::filesystem::path work_tree, std::filesystem::path dir, Config config,
             std::unique_ptr<Backend> backend);
  void read_settings();

  std::filesystem::path work_tree_, dir_;
  Config config_;
  std::unique_ptr<Backend> backend_;
  StoreSettings settings_;
  bool bare_ = false;
  int format_version_ = kFormatVersion;
  std::optional<objects::Signature> mover_;
};

}  // namespace mvcs::vcs
