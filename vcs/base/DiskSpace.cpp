#include "vcs/base/DiskSpace.h"

#include <sys/stat.h>
#include <sys/statvfs.h>

#include <cerrno>

namespace mvcs::vcs {
namespace fs = std::filesystem;

namespace {

// The nearest existing directory at or above `file`.
fs::path existing_dir(fs::path p) {
  std::error_code ec;
  while (!p.empty() && !fs::is_directory(p, ec)) {
    if (p == p.parent_path()) break;
    p = p.parent_path();
  }
  return p.empty() ? fs::path(".") : p;
}

// Where the file system holding `dir` is mounted: the highest directory above it on the
// same device.
fs::path mount_point(const fs::path& dir) {
  std::error_code ec;
  fs::path p = fs::absolute(dir, ec).lexically_normal();
  struct stat st;
  if (::stat(p.c_str(), &st) != 0) return p;
  dev_t dev = st.st_dev;
  while (p.has_parent_path() && p.parent_path() != p) {
    struct stat up;
    if (::stat(p.parent_path().c_str(), &up) != 0 || up.st_dev != dev) break;
    p = p.parent_path();
  }
  return p;
}

}  // namespace

bool out_of_space(int err, const fs::path& file) {
  if (err == ENOSPC || err == EDQUOT) return true;
  if (err != EIO && err != 0) return false;
  struct statvfs sv;
  if (::statvfs(existing_dir(file).c_str(), &sv) != 0) return false;
  // Less than 1% or 1 MiB left: a short write was the disk filling up.
  uint64_t avail = uint64_t(sv.f_bavail) * sv.f_frsize, total = uint64_t(sv.f_blocks) * sv.f_frsize;
  return avail < (uint64_t(1) << 20) || avail * 100 < total;
}

std::string out_of_space_message(const fs::path& file) {
  fs::path dir = existing_dir(file);
  std::string msg = "no space left on device: the file system mounted at " + mount_point(dir).string() +
                    " (holding " + file.string() + ")";
  struct statvfs sv;
  if (::statvfs(dir.c_str(), &sv) == 0)
    msg += " has " + std::to_string(uint64_t(sv.f_bavail) * sv.f_frsize) + " bytes free of " +
           std::to_string(uint64_t(sv.f_blocks) * sv.f_frsize);
  return msg;
}

}  // namespace mvcs::vcs
