// A repository: its work tree, its .mvcs directory, its configuration and its store.
//
// Layout: WORK/.mvcs/config (format version, settings), WORK/.mvcs/store/ (LMDB).
// A repository is opened once per command and passed explicitly (no global state).
// Every mutating operation runs in one write transaction from begin(true).
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "vcs/Backend.h"
#include "vcs/Config.h"

namespace mvcs::vcs {

inline constexpr int kFormatVersion = 1;

struct RepositorySettings {
  int keyframe_interval = 16;  // a keyframe every this many versions of a mesh
  int compression_level = 3;   // zstd level for new objects (gc uses gc_level)
  int gc_level = 19;
};

class Repository {
 public:
  // Creates DIR/.mvcs with branch `main` unborn. Raises Error(AlreadyExists).
  static Repository init(const std::filesystem::path& dir);
  // Finds the repository containing `start` (searching upward). Raises
  // Error(NotARepository), or Error(UnsupportedFormat) for a newer format version.
  static Repository open(const std::filesystem::path& start);
  // A repository whose store lives in memory (MemoryBackend) over `work_tree`; the same
  // operations work on it, for tests. Its config is not persisted.
  static Repository in_memory(const std::filesystem::path& work_tree);

  const std::filesystem::path& work_tree() const { return work_tree_; }
  const std::filesystem::path& dir() const { return dir_; }
  Config& config() { return config_; }
  const RepositorySettings& settings() const { return settings_; }
  Backend& backend() { return *backend_; }
  std::unique_ptr<Transaction> begin(bool write) { return backend_->begin(write); }

 private:
  Repository(std::filesystem::path work_tree, std::filesystem::path dir, Config config,
             std::unique_ptr<Backend> backend);
  void read_settings();

  std::filesystem::path work_tree_, dir_;
  Config config_;
  std::unique_ptr<Backend> backend_;
  RepositorySettings settings_;
};

}  // namespace mvcs::vcs
