// The one error a mesh parser raises: where the input is wrong and how.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace mvcs::core {

class ParseError : public std::runtime_error {
 public:
  // `file` is the name used in messages (a path, or "<stdin>"); `line` is 1-based, or 0
  // when the problem is not tied to a line (binary formats give a byte offset in `what`).
  ParseError(std::string file, size_t line, const std::string& message)
      : std::runtime_error(format(file, line, message)),
        file_(std::move(file)), line_(line), message_(message) {}

  const std::string& file() const { return file_; }
  size_t line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, size_t line, const std::string& m) {
    return line ? file + ":" + std::to_string(line) + ": " + m : file + ": " + m;
  }
  std::string file_;
  size_t line_;
  std::string message_;
};

}  // namespace mvcs::core
