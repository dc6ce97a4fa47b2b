// Helpers shared by the core mesh format tests: shared test data and round-trip checks.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/MeshFile.h"

namespace mvcs::core::test {

inline std::filesystem::path shared_data() { return std::filesystem::path(MVCS_SHARED_DIR) / "data"; }

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The first member in which two meshes differ, for failure messages ("" if equal).
inline std::string first_difference(const Mesh& a, const Mesh& b) {
#define MVCS_DIFF(member) \
  if (!(a.member == b.member)) return #member;
  MVCS_DIFF(format) MVCS_DIFF(encoding) MVCS_DIFF(positions_are_float32) MVCS_DIFF(vertex_columns)
  MVCS_DIFF(texcoord_dim) MVCS_DIFF(face_offsets) MVCS_DIFF(corner_vertices) MVCS_DIFF(corner_texcoords)
  MVCS_DIFF(corner_normals) MVCS_DIFF(face_columns) MVCS_DIFF(names) MVCS_DIFF(face_objects)
  MVCS_DIFF(face_groups) MVCS_DIFF(face_materials) MVCS_DIFF(face_smoothing) MVCS_DIFF(polylines)
  MVCS_DIFF(material_libraries) MVCS_DIFF(comments) MVCS_DIFF(header) MVCS_DIFF(off_keyword) MVCS_DIFF(ply)
#undef MVCS_DIFF
  if (!(a == b)) return "positions, texcoords or normals (bits)";
  return "";
}

// read(write(m)) == m, and writing that again gives the same bytes.
inline ::testing::AssertionResult round_trips(const Mesh& m, const std::string& name = "mesh") {
  std::string written = write_mesh(m);
  Mesh again;
  try {
    again = read_mesh(written, m.format, name + " (written)");
  } catch (const ParseError& e) {
    return ::testing::AssertionFailure() << "the written file does not parse: " << e.what();
  }
  if (!(again == m)) return ::testing::AssertionFailure() << name << ": re-read differs in " << first_difference(m, again);
  if (write_mesh(again) != written) return ::testing::AssertionFailure() << name << ": second write differs";
  return ::testing::AssertionSuccess();
}

}  // namespace mvcs::core::test
