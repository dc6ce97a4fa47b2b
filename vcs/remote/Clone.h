// `mvcs clone`: a new repository holding everything a remote's branches and tags reach.
//
// Makes DIR (which must not exist, or be empty), adds remote "origin" with SRC, fetches
// into refs/remotes/origin/*, then creates the remote's HEAD branch (or main) with its
// upstream set and checks it out. With `bare`, DIR is a bare repository whose
// refs/heads/* mirror the remote's, and nothing is checked out. No hooks or remote
// configuration are copied. On failure DIR is removed if clone created it.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "vcs/remote/Connection.h"
#include "vcs/remote/Fetch.h"
#include "vcs/base/Progress.h"

namespace mvcs::vcs {

struct CloneResult {
  std::filesystem::path dir;
  FetchResult fetched;
  std::optional<std::string> branch;  // checked out (nullopt: the remote is empty, or bare)
  size_t files_written = 0;
};

// The directory a clone of `url` makes by default: the last path component, less ".mvcs".
std::string default_clone_dir(const std::string& url);

// `mover` (not bare only): who moves the new repository's refs, for its reflog
// (Repository::set_ref_mover); nullopt logs nothing.
CloneResult clone(const std::string& url, const std::filesystem::path& dir, bool bare, const ConnectOptions& connect,
                  Progress* progress = nullptr, const std::optional<objects::Signature>& mover = std::nullopt);

}  // namespace mvcs::vcs
