// Matching repo paths against what a user named: a file, or a directory and all below.
// The one rule every command's PATH arguments follow (add, rm, mv, status, diff, log,
// restore, reset, lint, ...) and the ignore rules' base directories.
//
// A spec is a repo path as to_repo_path() (vcs/worktree/WorkTree.h) makes it: relative to
// the work tree's root, '/'-separated, no "." or ".." components, no trailing '/'; ""
// names the whole tree. Matching is by whole components: "a" matches "a" and "a/b.obj",
// never "ab.obj". A spec holding '*', '?' or '[' is also a glob, as git's pathspecs are:
// fnmatch(3) without FNM_PATHNAME, so "*.png" matches "textures/wood.png" too.
#pragma once

#include <fnmatch.h>

#include <string>
#include <string_view>
#include <vector>

namespace mvcs::vcs {

// Whether `path` lies strictly below directory `dir` ("" is the root: every path but "").
inline bool path_below(std::string_view path, std::string_view dir) {
  if (dir.empty()) return !path.empty();
  return path.size() > dir.size() && path.substr(0, dir.size()) == dir && path[dir.size()] == '/';
}

// Whether `spec` is a glob (see above).
inline bool path_spec_is_glob(std::string_view spec) { return spec.find_first_of("*?[") != spec.npos; }

// Whether `path` is `spec` or lies below it, or matches it as a glob; "" matches everything.
inline bool path_matches(std::string_view path, std::string_view spec) {
  if (spec.empty() || path == spec || path_below(path, spec)) return true;
  return path_spec_is_glob(spec) && ::fnmatch(std::string(spec).c_str(), std::string(path).c_str(), 0) == 0;
}

// Whether `path` matches one of `specs`; no specs at all match everything.
inline bool path_matches_any(std::string_view path, const std::vector<std::string>& specs) {
  if (specs.empty()) return true;
  for (const auto& s : specs)
    if (path_matches(path, s)) return true;
  return false;
}

}  // namespace mvcs::vcs
