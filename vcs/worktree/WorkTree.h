// The work tree on disk: safe path handling, listing, reading and atomic writing.
//
// Repository paths ("repo paths") are relative, '/'-separated, and each component is a
// valid tree entry name (objects::valid_entry_name): no "..", no absolute paths, nothing
// inside .mvcs. Every write goes to a temporary file in the target's directory and is
// renamed into place (vcs/base/AtomicFile.h).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "vcs/base/AtomicFile.h"
#include "vcs/store/Index.h"

namespace mvcs::vcs {

bool valid_repo_path(std::string_view path);

// Raises Error(BadPath), naming the path and the limit, for a repo path longer than a
// tree may hold (objects::kMaxPathBytes): what add and mv refuse before staging it.
void check_path_length(const std::string& repo_path);

// `user_path` (relative to `cwd`, or absolute) as a repo path of `work_tree`; "" for the
// work tree itself. Raises Error(BadPath) when it lies outside or inside .mvcs.
std::string to_repo_path(const std::filesystem::path& work_tree, const std::filesystem::path& cwd,
                         const std::filesystem::path& user_path);

// Every regular file below `work_tree` (or below `under`, a repo path), as sorted repo
// paths, skipping .mvcs. Symbolic links are not followed.
std::vector<std::string> list_work_files(const std::filesystem::path& work_tree, const std::string& under = "");

// Raises Error(BadPath) when a directory on the way to `repo_path` is a symbolic link,
// through which a write or delete could leave the work tree.
void check_no_symlink_parents(const std::filesystem::path& work_tree, const std::string& repo_path);

bool stat_file(const std::filesystem::path& file, FileStat& out, bool& executable);

// Removes the temporary files (NAME.mvcs-tmp-N, vcs/base/AtomicFile.h) that an
// interrupted write of any of `repo_paths` left beside it: what a command about to write
// those paths calls first, so that a re-run leaves none behind. One directory listing per
// directory.
void remove_stale_temporaries(const std::filesystem::path& work_tree, const std::vector<std::string>& repo_paths);
// Removes a work file and then any directories it leaves empty, up to `work_tree`.
void remove_work_file(const std::filesystem::path& work_tree, const std::string& repo_path);

int64_t now_ns();

}  // namespace mvcs::vcs
