// git's --pretty/--format for `mvcs log` (and --touching): the built-in styles and the
// placeholders of a custom format.
//
// Placeholders: %H %h (commit id, full and 7 digits), %T %t (tree), %P %p (parents), %an
// %ae %ad %ar %at (author name, email, date in the default form, relative, Unix), the same
// with c for the committer, %s (subject), %b (body), %B (raw message), %d (" (HEAD ->
// main, origin/main)"), %D (the same bare), %n (newline), %% (a percent sign). An unknown
// placeholder is printed as it is, as git does.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>

#include "commands/CommitFormat.h"

namespace mvcs::commands {

struct LogFormat {
  enum class Style { Medium, Short, Full, Oneline, Custom };
  Style style = Style::Medium;
  std::string format;      // Custom: the placeholders' text
  bool terminator = true;  // Custom: tformat (a newline after each) or format: (between)
};

// "oneline", "short", "medium", "full", "format:F", "tformat:F", or F holding a '%'
// (tformat, as git reads it). Raises vcs::Error(BadInput) for anything else.
LogFormat parse_pretty(const std::string& value);

// git's relative date: "5 seconds ago", "3 hours ago", "2 weeks ago", "1 year, 2 months ago".
std::string relative_date(int64_t then, int64_t now);

// `format` with its placeholders filled in for `e`.
std::string expand_format(const std::string& format, const vcs::LogEntry& e, const Decorations& d, int64_t now);

// One commit in `f`'s style (without --stat or -p): every line after `prefix`, the first
// after `first_prefix`. A Custom format without terminator writes no final newline.
void print_entry(std::ostream& out, const vcs::LogEntry& e, const Decorations& d, const LogFormat& f, int64_t now,
                 const std::string& first_prefix, const std::string& prefix);

}  // namespace mvcs::commands
