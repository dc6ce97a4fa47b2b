// git-style configuration files ("[section]\n\tkey = value"), keys as "section.key".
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
  void set(const std::string& key, const std::string& value);  // key "section.name"
  bool unset(const std::string& key);
  const std::map<std::string, std::string>& entries() const { return entries_; }
  // Writes atomically (temporary file, then rename).
  void save() const;
  const std::filesystem::path& file() const { return file_; }

  static bool valid_key(const std::string& key);

 private:
  std::filesystem::path file_;
  std::map<std::string, std::string> entries_;
};

}  // namespace mvcs::vcs
