// What to tell a user whose write failed for want of space: which file system is full.
// A write that fails with ENOSPC (or EDQUOT), or LMDB's EIO for a short write, names the
// file system holding the file, where it is mounted, and how much it has left.
#pragma once

#include <filesystem>
#include <string>

namespace mvcs::vcs {

// Whether `err` (an errno value) says the file system holding `file` ran out of space:
// ENOSPC or EDQUOT, or EIO / a short write (0) while it has almost nothing left.
bool out_of_space(int err, const std::filesystem::path& file);

// "no space left on device: the file system mounted at MOUNT (holding FILE) has N bytes
// free of M".
std::string out_of_space_message(const std::filesystem::path& file);

}  // namespace mvcs::vcs
