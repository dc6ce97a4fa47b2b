#include "vcs/base/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstring>
#include <random>
#include <utility>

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

// A new temporary file beside `file` (its directory created if missing), open for writing.
int open_temporary(const fs::path& file, bool executable, fs::path& tmp) {
  std::error_code ec;
  if (file.has_parent_path()) fs::create_directories(file.parent_path(), ec);
  std::random_device rd;
  tmp = file;
  tmp += ".mvcs-tmp-" + std::to_string(rd());
  int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, executable ? 0777 : 0666);
  if (fd < 0) throw write_error(tmp, errno);
  return fd;
}

// 0, or the errno of the write that failed.
int write_all(int fd, std::string_view bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n == 0 ? ENOSPC : errno;  // write() stores nothing only when the disk is full
    done += size_t(n);
  }
  return 0;
}

// 0, or the errno of the fsync that failed.
int sync_file(int fd) { return ::fsync(fd) != 0 ? errno : 0; }

// Closes `fd` and, unless `err` (an earlier failure) or the close fails, renames `tmp`
// over `file`; removes `tmp` on any failure.
void close_and_rename(int fd, const fs::path& tmp, const fs::path& file, int err) {
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) {
    ::unlink(tmp.c_str());
    throw write_error(file, err);
  }
  if (::rename(tmp.c_str(), file.c_str()) != 0) {
    int e = errno;
    ::unlink(tmp.c_str());
    throw Error(ErrorCode::Io, file.string() + ": " + std::strerror(e));
  }
}

}  // namespace

void write_file_atomic(const fs::path& file, std::string_view bytes, bool executable) {
  fs::path tmp;
  int fd = open_temporary(file, executable, tmp);
  int err = write_all(fd, bytes);
  if (err == 0) err = sync_file(fd);
  close_and_rename(fd, tmp, file, err);
}

AtomicFileWriter::AtomicFileWriter(const fs::path& file, bool executable) : file_(file) {
  fd_ = open_temporary(file, executable, tmp_);
  worker_ = std::thread([this] { drain(); });
}

AtomicFileWriter::~AtomicFileWriter() {
  if (fd_ < 0) return;  // committed, or commit() failed and cleaned up
  close();
  worker_.join();
  ::close(fd_);
  ::unlink(tmp_.c_str());
}

void AtomicFileWriter::append(std::string piece) {
  if (int e = error_.load()) throw write_error(file_, e);
  std::lock_guard<std::mutex> lock(mutex_);
  pieces_.push_back(std::move(piece));
  wake_.notify_one();
}

void AtomicFileWriter::close() {
  std::lock_guard<std::mutex> lock(mutex_);
  closed_ = true;
  wake_.notify_one();
}

void AtomicFileWriter::commit() {
  close();
  worker_.join();
  const int fd = fd_;
  fd_ = -1;
  close_and_rename(fd, tmp_, file_, error_.load());
}

void AtomicFileWriter::drain() {
  for (size_t next = 0;; ++next) {
    const std::string* piece = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return next < pieces_.size() || closed_; });
      if (next == pieces_.size()) break;
      piece = &pieces_[next];  // a deque's elements stay put as it grows
    }
    if (error_.load() == 0)
      if (int e = write_all(fd_, *piece)) error_ = e;
  }
  if (error_.load() == 0)
    if (int e = sync_file(fd_)) error_ = e;
}

}  // namespace mvcs::vcs
