#include "vcs/repo/Config.h"

#include <fstream>
#include <sstream>

#include "vcs/base/Error.h"
#include "vcs/base/AtomicFile.h"

namespace mvcs::vcs {
namespace {

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

bool Config::valid_key(const std::string& key) {
  size_t dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) return false;
  for (char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')) return false;
  return true;
}

Config Config::load(const std::filesystem::path& file) {
  Config c;
  c.file_ = file;
  std::ifstream in(file);
  if (!in) return c;
  std::string line, section;
  size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    std::string t = trim(line);
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    if (t.front() == '[') {
      if (t.back() != ']') throw Error(ErrorCode::BadInput, file.string() + ":" + std::to_string(n) + ": bad section header");
      section = lower(trim(t.substr(1, t.size() - 2)));
      continue;
    }
    size_t eq = t.find('=');
    if (eq == std::string::npos || section.empty())
      throw Error(ErrorCode::BadInput, file.string() + ":" + std::to_string(n) + ": expected 'key = value'");
    c.entries_[section + "." + lower(trim(t.substr(0, eq)))] = trim(t.substr(eq + 1));
  }
  return c;
}

std::optional<std::string> Config::get(const std::string& key) const {
  auto it = entries_.find(lower(key));
  if (it == entries_.end()) return std::nullopt;
  return it->second;
}

void Config::set(const std::string& key, const std::string& value) { entries_[lower(key)] = value; }
bool Config::unset(const std::string& key) { return entries_.erase(lower(key)) > 0; }

void Config::save() const {
  std::ostringstream out;
  std::string section;
  for (const auto& [key, value] : entries_) {
    size_t dot = key.find('.');
    std::string s = key.substr(0, dot), k = key.substr(dot + 1);
    if (s != section) {
      out << "[" << s << "]\n";
      section = s;
    }
    out << "\t" << k << " = " << value << "\n";
  }
  write_file_atomic(file_, out.str(), false);
}

}  // namespace mvcs::vcs
