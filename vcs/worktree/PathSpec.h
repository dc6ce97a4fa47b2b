// Matching repo paths against what a user named: a file, or a directory and all below.
#pragma once

#include <string>
#include <string_view>

namespace mvcs::vcs {

// Whether `path` is `spec` or lies below it; "" matches everything.
inline bool path_matches(std::string_view path, std::string_view spec) {
  if (spec.empty() || path == spec) return true;
  return path.size() > spec.size() && path.substr(0, spec.size()) == spec && path[spec.size()] == '/';
}

}  // namespace mvcs::vcs
