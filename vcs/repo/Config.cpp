#include "vcs/repo/Config.h"

#include <fstream>
#include <sstream>

#include "vcs/base/Error.h"
#include "vcs/base/AtomicFile.h"

namespace mvcs::vcs {
namespace {

bool space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

std::string trim(const std::string& s) {
  size_t b = s.find_first_not_of(" \t\r"), e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

std::string lower(std::string s) {
  for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Whether the file's syntax can hold `key` on one line: a section, a name, and nothing
// that ends either or starts a value.
bool storable_key(const std::string& key) {
  size_t dot = key.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size()) return false;
  for (unsigned char c : key)
    if (c < 0x20 || c == 0x7F || c == ' ' || c == '=' || c == '[' || c == ']') return false;
  return true;
}

// git's quoting (config.c, write_pair): quotes keep leading and trailing whitespace and
// make '#' and ';' data rather than comments; the escapes keep the value on its line.
std::string quote_value(const std::string& v) {
  bool quote = !v.empty() && (space(v.front()) || space(v.back()));
  std::string body;
  for (char c : v) {
    switch (c) {
      case '\n': body += "\\n"; break;
      case '\t': body += "\\t"; break;
      case '\b': body += "\\b"; break;
      case '"': body += "\\\""; break;
      case '\\': body += "\\\\"; break;
      case '#':
      case ';': quote = true; body += c; break;
      default: body += c;
    }
  }
  return quote ? "\"" + body + "\"" : body;
}

// git's parse_value on one line (line continuations are joined by the caller). nullopt
// when a quote is left open.
std::optional<std::string> parse_value(std::string_view s) {
  std::string out;
  bool quoted = false;
  size_t pending_space = 0;
  for (size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (!quoted && space(c)) {
      if (!out.empty()) ++pending_space;
      continue;
    }
    if (!quoted && (c == '#' || c == ';')) break;
    out.append(pending_space, ' ');
    pending_space = 0;
    if (c == '"') {
      quoted = !quoted;
      continue;
    }
    if (c == '\\' && i + 1 < s.size()) {
      char e = s[++i];
      switch (e) {
        case 'n': out += '\n'; break;
        case 't': out += '\t'; break;
        case 'b': out += '\b'; break;
        case '"':
        case '\\': out += e; break;
        default: out += '\\'; out += e;  // files of older mvcs wrote values raw
      }
      continue;
    }
    out += c;
  }
  if (quoted) return std::nullopt;
  return out;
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
    size_t first = ++n;
    // A backslash at the end of a line continues the value on the next one (git).
    auto continues = [](const std::string& l) {
      size_t k = 0;
      while (k < l.size() && l[l.size() - 1 - k] == '\\') ++k;
      return k % 2 == 1;
    };
    while (continues(line)) {
      std::string more;
      if (!std::getline(in, more)) break;
      line.pop_back();
      line += more;
      ++n;
    }
    std::string t = trim(line);
    if (t.empty() || t[0] == '#' || t[0] == ';') continue;
    auto bad = [&](const char* what) {
      return Error(ErrorCode::BadInput, file.string() + ":" + std::to_string(first) + ": " + what);
    };
    if (t.front() == '[') {
      if (t.back() != ']') throw bad("bad section header");
      section = lower(trim(t.substr(1, t.size() - 2)));
      continue;
    }
    size_t eq = t.find('=');
    if (eq == std::string::npos || section.empty()) throw bad("expected 'key = value'");
    auto value = parse_value(std::string_view(t).substr(eq + 1));
    if (!value) throw bad("a quoted value does not end on its line");
    c.entries_[section + "." + lower(trim(t.substr(0, eq)))] = std::move(*value);
  }
  return c;
}

std::optional<std::string> Config::get(const std::string& key) const {
  auto it = entries_.find(lower(key));
  if (it == entries_.end()) return std::nullopt;
  return it->second;
}

void Config::set(const std::string& key, const std::string& value) {
  if (!storable_key(key)) throw Error(ErrorCode::BadInput, "invalid config key '" + key + "'");
  entries_[lower(key)] = value;
}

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
    out << "\t" << k << " = " << quote_value(value) << "\n";
  }
  write_file_atomic(file_, out.str(), false);
}

}  // namespace mvcs::vcs
