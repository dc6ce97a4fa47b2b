#include "vcs/base/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <random>

#include "vcs/base/DiskSpace.h"
#include "vcs/base/Error.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

std::string read_file(const fs::path& file) {
  int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(ErrorCode::Io, file.string() + ": " + std::strerror(errno));
  struct stat st;
  if (fstat(fd, &st) != 0) {
    ::close(fd);
    throw Error(ErrorCode::Io, file.string() + ": " + std::strerror(errno));
  }
  std::string data(size_t(st.st_size), '\0');
  size_t got = 0;
  while (got < data.size()) {
    ssize_t n = ::read(fd, data.data() + got, data.size() - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      ::close(fd);
      throw Error(ErrorCode::Io, file.string() + ": read failed");
    }
    got += size_t(n);
  }
  ::close(fd);
  return data;
}

namespace {

// The error for a failed write of `file`: a full disk says so and names its file system.
Error write_error(const fs::path& file, int err) {
  if (out_of_space(err, file)) return Error(ErrorCode::Io, file.string() + ": " + out_of_space_message(file));
  return Error(ErrorCode::Io, file.string() + ": " + std::strerror(err));
}

}  // namespace

void write_file_atomic(const fs::path& file, std::string_view bytes, bool executable) {
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  std::random_device rd;
  fs::path tmp = file;
  tmp += ".mvcs-tmp-" + std::to_string(rd());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, executable ? 0777 : 0666);
  if (fd < 0) throw write_error(tmp, errno);
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      int e = n == 0 ? ENOSPC : errno;  // write() stores nothing only when the disk is full
      ::close(fd);
      ::unlink(tmp.c_str());
      throw write_error(file, e);
    }
    done += size_t(n);
  }
  int e = ::fsync(fd) != 0 ? errno : 0;
  if (::close(fd) != 0 && e == 0) e = errno;
  if (e != 0) {
    ::unlink(tmp.c_str());
    throw write_error(file, e);
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    throw Error(ErrorCode::Io, file.string() + ": " + std::strerror(e));
  }
}

}  // namespace mvcs::vcs
