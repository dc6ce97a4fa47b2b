// The line and token scanner shared by the text parsers (OBJ, OFF, ASCII PLY, ASCII STL).
//
// Contract
// - Works in place over bytes that outlive it; nothing is copied except continued lines.
// - A UTF-8 byte order mark at the very start is skipped.
// - Lines end at '\n'; trailing '\r's are not part of a line, so CRLF and LF files scan
//   identically. Line numbers are 1-based; line() is the line of the last line or token
//   returned (of its first line, for a joined continuation).
// - Whitespace inside a line is ' ', '\t', '\r', '\v', '\f'.
// - Line mode (next_line) and token mode (next_token*) can be interleaved; both advance
//   the same position. In token mode, when a comment sink is set, a token starting with
//   '#' begins a comment that runs to the end of its line: its text after the '#' is
//   appended to the sink and it is not returned as a token.
// - All errors are ParseError(name, line, message); fail() uses the current line().
// - Numbers: to_double() accepts what std::from_chars(double) accepts (including "nan",
//   "inf", exponents) plus one leading '+'; the whole token must be the number. Values
//   that overflow or underflow the type are errors, never silently inf or 0.
#pragma once

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/ParseError.h"

namespace mvcs::core {

class TextScanner {
 public:
  TextScanner(std::string_view text, const std::string& name);

  const std::string& name() const { return name_; }
  size_t line() const { return line_; }
  bool at_end() const { return pos_ == end_; }
  // Bytes consumed so far, counted from the start of the text given (BOM included).
  size_t offset() const { return size_t(pos_ - begin_); }
  std::string_view rest() const { return {pos_, size_t(end_ - pos_)}; }

  // Throws ParseError at the line of the first NUL byte between here and the end.
  void reject_nul() const;
  // Its message, for a NUL at byte `offset` of the text.
  static std::string nul_message(size_t offset);

  // --- line mode ----------------------------------------------------------------------
  // The rest of the current line (without '\n' and trailing '\r's); false at the end.
  bool next_line(std::string_view& line);
  // If `line` (the last one returned by next_line, or a suffix of it) ends in a
  // backslash, joins the following lines (each backslash-newline becomes one space) and
  // returns the joined text, which stays valid until the next call; otherwise `line`.
  std::string_view join_continued(std::string_view line);

  // --- token mode ---------------------------------------------------------------------
  void set_comment_sink(std::vector<std::string>* sink) { comments_ = sink; }
  // The next token, across line ends; false at the end of the text.
  bool next_token(std::string_view& token);
  // The next token on the current line; false (consuming nothing but blanks and a
  // comment) when the line ends first.
  bool next_token_on_line(std::string_view& token);
  // The next token; at the end of the text, an error naming `what` (at the line of the
  // last token read).
  std::string_view expect_token(const char* what);

  // --- numbers ------------------------------------------------------------------------
  // Parses a double starting at p (optional '+'); returns the end, or nullptr.
  static const char* parse_double(const char* p, const char* end, double& value) {
    if (p != end && *p == '+' && end - p > 1 && p[1] != '-' && p[1] != '+') ++p;
    auto r = std::from_chars(p, end, value);
    return r.ec == std::errc() ? r.ptr : nullptr;
  }
  double to_double(std::string_view token) const;
  // The same for a binary32: the nearest float to the text (not a rounded double).
  float to_float(std::string_view token) const;
  // A non-negative decimal integer no larger than `max`.
  uint64_t to_uint(std::string_view token, uint64_t max, const char* what) const;

  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_at(size_t line, const std::string& message) const;
  // A token quoted for an error message, shortened if long.
  static std::string quote(std::string_view token);

  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

 private:
  // Skips blanks and, with a sink, comments; crosses line ends only if `cross_lines`.
  bool skip_to_token(bool cross_lines);

  const char* begin_;
  const char* pos_;
  const char* end_;
  std::string name_;
  size_t line_ = 1;      // line of the last item returned
  size_t pos_line_ = 1;  // line that pos_ is on
  std::vector<std::string>* comments_ = nullptr;
  std::string joined_;
};

}  // namespace mvcs::core
