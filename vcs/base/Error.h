// The typed errors of the vcs library. Commands map them to messages and exit codes in one
// place (commands/CommandRunner.h): HookFailed and Conflict exit 1, every other code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace mvcs::vcs {

enum class ErrorCode {
  NotARepository,     // no .mvcs above the given directory
  AlreadyExists,      // init over an existing repository, branch that exists, ...
  UnsupportedFormat,  // the repository was written by a newer mvcs
  BadRevision,        // a revision that names nothing, or is ambiguous
  BadPath,            // a path outside the work tree, or into .mvcs
  BadInput,           // a file that does not parse (the message has file:line)
  NotFound,           // a path, branch or tag that does not exist
  MissingObject,      // an object referenced but absent from the store
  WouldOverwrite,     // checkout/switch over uncommitted changes
  RefConflict,        // a ref moved under a compare-and-swap
  Refused,            // an operation git would refuse too (delete the current branch, ...)
  Io,                 // the file system failed
  HookFailed,         // a pre-* or commit-msg hook said no (commands exit 1, as git)
  Conflict,           // revert/stash cannot apply cleanly (commands exit 1)
};

class Error : public std::runtime_error {
 public:
  Error(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

}  // namespace mvcs::vcs
