// git-style configuration files ("[section]\n\tkey = value"), keys as "section.key".
//
// Values are written and read as git does: a value with leading or trailing whitespace,
// or with '#' or ';', is written in double quotes; newline, tab, backspace, '"' and '\'
// are written as \n, \t, \b, \" and \\. Reading follows git's rules (quotes, those
// escapes, '#' and ';' comments outside quotes, whitespace outside quotes trimmed at
// the ends; an unknown escape is kept as written), so every value set() takes reads back
// unchanged and no value can add a line of its own to the file.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mvcs::vcs {

class Config {
 public:
  // Reads `file` if it exists; a malformed line raises Error(BadInput) with file:line.
  static Config load(const std::filesystem::path& file);

  std::optional<std::string> get(const std::string& key) const;
  // key "section.name". Raises Error(BadInput) for a key the file cannot hold (no dot,
  // control characters, '=', '[', ']', whitespace).
  void set(const std::string& key, const std::string& value);
  bool unset(const std::string& key);
  const std::map<std::string, std::string>& entries() const { return entries_; }
  // Writes atomically (temporary file, then rename).
  void save() const;
  const std::filesystem::path& file() const { return file_; }

  // What a user may type as a key: letters, digits, '-', '_' and dots, with a section.
  static bool valid_key(const std::string& key);

 private:
  std::filesystem::path file_;
  std::map<std::string, std::string> entries_;
};

}  // namespace mvcs::vcs
