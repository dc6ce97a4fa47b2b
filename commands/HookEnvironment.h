// What commands add to a hook's environment: like git, which puts its exec path first on
// PATH, the directory of the running mvcs comes first so hooks that call `mvcs` get the
// same build that runs them.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace mvcs::commands {

inline std::vector<std::pair<std::string, std::string>> hook_environment() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  const char* path = std::getenv("PATH");
  std::string dir = exe.parent_path().string();
  return {{"PATH", path && *path ? dir + ":" + path : dir}};
}

}  // namespace mvcs::commands
