#include "vcs/worktree/IgnoreRules.h"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "vcs/worktree/PathSpec.h"
#include "vcs/worktree/WorkTree.h"

namespace mvcs::vcs {
namespace fs = std::filesystem;

namespace {

// Matches a bracket expression starting after '['; `p` moves past its ']'.
// Returns -1 when the class is malformed (no closing ']': git then matches nothing).
int match_class(std::string_view pat, size_t& p, char c) {
  bool negated = p < pat.size() && (pat[p] == '!' || pat[p] == '^');
  if (negated) ++p;
  bool matched = false, first = true;
  while (p < pat.size() && (first || pat[p] != ']')) {
    first = false;
    char lo = pat[p];
    if (lo == '\\' && p + 1 < pat.size()) lo = pat[++p];
    ++p;
    if (p + 1 < pat.size() && pat[p] == '-' && pat[p + 1] != ']') {
      char hi = pat[p + 1];
      p += 2;
      if (hi == '\\' && p < pat.size()) hi = pat[p++];
      if (lo <= c && c <= hi) matched = true;
    } else if (lo == c) {
      matched = true;
    }
  }
  if (p >= pat.size()) return -1;
  ++p;  // ']'
  return matched != negated ? 1 : 0;
}

bool match_from(std::string_view pat, size_t p, std::string_view text, size_t t) {
  while (p < pat.size()) {
    char pc = pat[p];
    if (pc == '*') {
      bool dbl = p + 1 < pat.size() && pat[p + 1] == '*';
      size_t q = p;
      while (q < pat.size() && pat[q] == '*') ++q;
      bool crosses = dbl && (p == 0 || pat[p - 1] == '/') && (q == pat.size() || pat[q] == '/');
      if (crosses) {
        if (q == pat.size()) return true;  // "x/**": everything below
        // "**/" matches zero or more whole directories.
        if (match_from(pat, q + 1, text, t)) return true;
        for (size_t i = t; i < text.size(); ++i)
          if (text[i] == '/' && match_from(pat, q + 1, text, i + 1)) return true;
        return false;
      }
      if (q == pat.size()) return text.find('/', t) == std::string_view::npos;
      for (size_t i = t; i <= text.size(); ++i) {
        if (match_from(pat, q, text, i)) return true;
        if (i < text.size() && text[i] == '/') break;
      }
      return false;
    }
    if (t >= text.size()) return false;
    char c = text[t];
    if (pc == '?') {
      if (c == '/') return false;
    } else if (pc == '[') {
      size_t q = p + 1;
      int m = match_class(pat, q, c);
      if (m != 1 || c == '/') return false;
      p = q;
      ++t;
      continue;
    } else if (pc == '\\' && p + 1 < pat.size()) {
      if (pat[++p] != c) return false;
    } else if (pc != c) {
      return false;
    }
    ++p;
    ++t;
  }
  return t == text.size();
}

}  // namespace

bool wildmatch(std::string_view pattern, std::string_view text) { return match_from(pattern, 0, text, 0); }

void IgnoreRules::add_file(const std::string& base, std::string_view text) {
  std::istringstream in{std::string(text)};
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    // Trailing spaces go unless escaped by a backslash.
    size_t end = line.size();
    while (end > 0 && line[end - 1] == ' ') {
      size_t bs = 0;
      for (size_t i = end - 1; i > 0 && line[i - 1] == '\\'; --i) ++bs;
      if (bs % 2) break;
      --end;
    }
    line.resize(end);
    if (line.empty()) continue;
    Rule r;
    r.base = base;
    if (line[0] == '!') {
      r.negate = true;
      line.erase(0, 1);
    }
    if (!line.empty() && line.back() == '/' && !(line.size() >= 2 && line[line.size() - 2] == '\\')) {
      r.dir_only = true;
      line.pop_back();
    }
    if (line.empty()) continue;
    r.anchored = line.find('/') != std::string::npos;
    if (line[0] == '/') line.erase(0, 1);
    r.pattern = line;
    rules_.push_back(std::move(r));
  }
}

int IgnoreRules::decide(std::string_view path, bool is_dir) const {
  for (auto it = rules_.rbegin(); it != rules_.rend(); ++it) {
    const Rule& r = *it;
    if (r.dir_only && !is_dir) continue;
    std::string_view rel = path;
    if (!r.base.empty()) {
      if (!path_below(path, r.base)) continue;
      rel = path.substr(r.base.size() + 1);
    }
    bool m;
    if (r.anchored) {
      m = wildmatch(r.pattern, rel);
    } else {
      size_t slash = rel.rfind('/');
      m = wildmatch(r.pattern, slash == std::string_view::npos ? rel : rel.substr(slash + 1));
    }
    if (m) return r.negate ? 0 : 1;
  }
  return -1;
}

bool IgnoreRules::ignored(std::string_view path, bool is_dir) const {
  if (rules_.empty()) return false;
  for (size_t i = path.find('/'); i != std::string_view::npos; i = path.find('/', i + 1))
    if (decide(path.substr(0, i), true) == 1) return true;
  return decide(path, is_dir) == 1;
}

IgnoreRules IgnoreRules::load(const fs::path& work_tree) { return load(work_tree, list_work_files(work_tree)); }

IgnoreRules IgnoreRules::load(const fs::path& work_tree, const std::vector<std::string>& listing) {
  std::vector<std::string> files;
  for (const std::string& f : listing)
    if (fs::path(f).filename() == kIgnoreFileName) files.push_back(f);
  // Shallower first: a deeper file's patterns win over those above it.
  std::stable_sort(files.begin(), files.end(), [](const std::string& a, const std::string& b) {
    return std::count(a.begin(), a.end(), '/') < std::count(b.begin(), b.end(), '/');
  });
  IgnoreRules rules;
  for (const std::string& f : files) {
    std::ifstream in(work_tree / f, std::ios::binary);
    if (!in) continue;
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    rules.add_file(fs::path(f).parent_path().generic_string(), text);
  }
  return rules;
}

}  // namespace mvcs::vcs
