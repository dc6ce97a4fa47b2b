// Whole-file reads and crash-safe whole-file writes: the one place mvcs replaces a file.
//
// write_file_atomic() writes to a temporary file beside the target (NAME.mvcs-tmp-N, in
// the same directory, so the rename cannot cross file systems), fsyncs it and renames it
// over the target: a reader or a crash sees the old file or the new one, never half. The
// temporary file is removed on every failure. Missing parent directories are created.
//
// AtomicFileWriter replaces a file the same way, its bytes given piece by piece and
// written on a second thread while the caller makes the next ones.
//
// Errors: Error(ErrorCode::Io) naming the file and the system's reason. Thread-safe.
#pragma once

#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>

namespace mvcs::vcs {

// The file's bytes. Error(Io) when it cannot be opened or read whole.
std::string read_file(const std::filesystem::path& file);

// Replaces `file` with `bytes`; mode 0777 (executable) or 0666, less the umask.
void write_file_atomic(const std::filesystem::path& file, std::string_view bytes, bool executable = false);

// One file being replaced: the temporary file is created at construction and written by
// a thread of the writer's own, in the order of append(); commit() waits for it, and
// renames the file over `file` once every piece is written and fsynced. Destroyed
// without a commit (or after a failed one), it leaves `file` as it was and removes the
// temporary file. One thread calls its methods.
class AtomicFileWriter {
 public:
  // Mode 0777 (executable) or 0666, less the umask. Error(Io) if the temporary file
  // cannot be created.
  AtomicFileWriter(const std::filesystem::path& file, bool executable);
  ~AtomicFileWriter();
  AtomicFileWriter(const AtomicFileWriter&) = delete;
  AtomicFileWriter& operator=(const AtomicFileWriter&) = delete;

  // Queues `piece`, kept until the writer is destroyed. Error(Io) if an earlier piece
  // failed to write (the disk full, say), so the caller can stop early.
  void append(std::string piece);
  // No more pieces: the thread writes what is queued and fsyncs while the caller goes on.
  void close();
  // Every piece appended, in order; stable once close() was called.
  const std::deque<std::string>& pieces() const { return pieces_; }
  // close(), then waits for the thread and renames. Error(Io) for any failed write,
  // fsync, close or rename, the temporary file removed.
  void commit();

 private:
  void drain();  // the thread's loop

  std::filesystem::path file_, tmp_;
  int fd_ = -1;
  std::deque<std::string> pieces_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool closed_ = false;
  std::atomic<int> error_{0};  // the errno of the first failure, 0 while none
  std::thread worker_;
};

}  // namespace mvcs::vcs
