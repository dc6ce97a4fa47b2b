// Running another program (hooks, the ssh transport): the one place mvcs spawns a process.
//
// The program is spawned directly (posix_spawnp, never through a shell), so arguments
// reach it as they are; a program name without '/' is looked up in PATH. The child gets
// our environment plus SpawnOptions::env, runs in SpawnOptions::cwd, and writes its
// standard error where ours goes. Its standard input and output are each ours, /dev/null,
// or a pipe to us. Pipes are socket pairs shut down in the unused direction, so that a
// write to a child that has stopped reading fails (EPIPE, with send's MSG_NOSIGNAL)
// instead of killing us with SIGPIPE.
//
// Errors: Error(Io) "cannot run WHAT: REASON" when the program cannot be started (absent,
// not executable), "waiting for WHAT: REASON" when waiting fails. What the program itself
// does is its exit status, never an exception.
//
// Lifetime: a Subprocess owns the child and our ends of its pipes. The destructor closes
// the ends it still holds and waits for the child, so no zombie is left; a child that
// does not end when its input closes blocks the destructor. Not thread-safe; movable.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace mvcs::vcs {

enum class ChildStream { Inherit, Null, Pipe };

struct SpawnOptions {
  std::vector<std::string> argv;  // argv[0]: the program (a path, or a name in PATH)
  std::vector<std::pair<std::string, std::string>> env;  // set or replaced for the child
  std::filesystem::path cwd;                              // empty: ours
  ChildStream in = ChildStream::Inherit, out = ChildStream::Inherit;
  std::string what;  // names the program in error messages (default: argv[0])
};

class Subprocess {
 public:
  // Starts the program. Raises Error(Io) when it cannot be started.
  explicit Subprocess(const SpawnOptions& options);
  ~Subprocess();
  Subprocess(Subprocess&& other) noexcept;
  Subprocess& operator=(Subprocess&&) = delete;
  Subprocess(const Subprocess&) = delete;
  Subprocess& operator=(const Subprocess&) = delete;

  // Our end of the child's standard input / output (ChildStream::Pipe only, else -1).
  // The caller owns the descriptor from then on and closes it.
  int take_stdin();
  int take_stdout();

  // Writes `bytes` to the child's standard input (ChildStream::Pipe), then closes it.
  // Returns false when the child stopped reading first: what it does then is its business.
  bool feed_stdin(std::string_view bytes);

  // Closes our ends still held and waits for the child. Returns its exit status, or
  // 128 + N when signal N killed it. Calling it again returns the same status.
  int wait();

 private:
  std::string what_;
  pid_t pid_ = -1;
  int in_ = -1, out_ = -1;
  int status_ = -1;
};

}  // namespace mvcs::vcs
