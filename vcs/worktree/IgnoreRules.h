// `.mvcsignore`: which untracked paths `status` and `add` leave alone, in git's syntax.
//
// A .mvcsignore file holds one pattern per line (gitignore(5)):
//   - blank lines and lines starting with `#` are skipped; `\#` and `\!` start a literal;
//   - trailing spaces are dropped unless escaped (`\ `);
//   - `!` re-includes what an earlier pattern excluded (not below an excluded directory);
//   - a trailing `/` matches directories only;
//   - a pattern with a `/` at its start or middle is anchored to the file's directory;
//     otherwise it matches the name at any depth below it;
//   - `*` and `?` do not match `/`; `[a-z]`, `[!x]`, `[^x]` are classes; `\` escapes;
//   - `**/x`, `x/**` and `x/**/y` match across any number of directories.
// Files in subdirectories apply below their own directory and win over those above.
// An excluded directory excludes everything below it. Tracked files are never ignored:
// callers check the index first.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace mvcs::vcs {

inline constexpr std::string_view kIgnoreFileName = ".mvcsignore";

// git's wildmatch with WM_PATHNAME: `*` and `?` stop at `/`; `**` between slashes (or at
// either end) crosses them.
bool wildmatch(std::string_view pattern, std::string_view text);

class IgnoreRules {
 public:
  // Every .mvcsignore in the work tree (not following symbolic links; none under .mvcs).
  // Unreadable files are skipped.
  static IgnoreRules load(const std::filesystem::path& work_tree);
  // The same from a listing of the work tree's files already made (list_work_files).
  static IgnoreRules load(const std::filesystem::path& work_tree, const std::vector<std::string>& files);

  // Adds the patterns of the .mvcsignore file in repo directory `base` ("" = the root).
  // Add shallower files before deeper ones.
  void add_file(const std::string& base, std::string_view text);

  // Whether repo path `path` (a file, or a directory with `is_dir`) is ignored.
  bool ignored(std::string_view path, bool is_dir = false) const;
  bool empty() const { return rules_.empty(); }

 private:
  struct Rule {
    std::string base;     // directory of its file, "" or "dir/sub" (no trailing slash)
    std::string pattern;  // without `!`, leading `/` and trailing `/`
    bool negate = false, dir_only = false, anchored = false;
  };
  // -1: no rule matches; 0: included; 1: excluded. For one path, ignoring its parents.
  int decide(std::string_view path, bool is_dir) const;

  std::vector<Rule> rules_;  // in precedence order: the last match wins
};

}  // namespace mvcs::vcs
