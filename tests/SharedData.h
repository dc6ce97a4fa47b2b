// The shared test data (../shared/data from the repository root, as CI lays it out).
#pragma once

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/MeshFile.h"

namespace mvcs::test {

inline std::filesystem::path shared_data() { return std::filesystem::path(MVCS_SHARED_DIR) / "data"; }

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// A mesh file parsed by its extension; `path` is absolute or relative to shared_data().
inline core::Mesh load_mesh(const std::filesystem::path& path) {
  std::filesystem::path p = path.is_absolute() ? path : shared_data() / path;
  return core::read_mesh(read_file(p), *core::format_from_path(p.string()), p.string());
}

// A boxship workflow snapshot, 0 to 306.
inline std::filesystem::path boxship(int step) {
  char name[32];
  std::snprintf(name, sizeof name, "%04d.obj", step);
  return shared_data() / "workflows/boxship" / name;
}

}  // namespace mvcs::test
