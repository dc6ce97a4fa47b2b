// Helpers shared by the core mesh format tests: shared test data and round-trip checks.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>

#include "core/MeshFile.h"
#include "tests/SharedData.h"

namespace mvcs::core::test {

using mvcs::test::read_file;
using mvcs::test::shared_data;

// The first member in which two meshes differ, for failure messages ("" if equal).
inline std::string first_difference(const Mesh& a, const Mesh& b) {
  const std::pair<const char*, bool> same[] = {
      {"format", a.format == b.format},
      {"encoding", a.encoding == b.encoding},
      {"positions_are_float32", a.positions_are_float32 == b.positions_are_float32},
      {"vertex_columns", a.vertex_columns == b.vertex_columns},
      {"texcoord_dim", a.texcoord_dim == b.texcoord_dim},
      {"face_offsets", a.face_offsets == b.face_offsets},
      {"corner_vertices", a.corner_vertices == b.corner_vertices},
      {"corner_texcoords", a.corner_texcoords == b.corner_texcoords},
      {"corner_normals", a.corner_normals == b.corner_normals},
      {"face_columns", a.face_columns == b.face_columns},
      {"names", a.names == b.names},
      {"face_objects", a.face_objects == b.face_objects},
      {"face_groups", a.face_groups == b.face_groups},
      {"face_materials", a.face_materials == b.face_materials},
      {"face_smoothing", a.face_smoothing == b.face_smoothing},
      {"polylines", a.polylines == b.polylines},
      {"material_libraries", a.material_libraries == b.material_libraries},
      {"comments", a.comments == b.comments},
      {"header", a.header == b.header},
      {"off_keyword", a.off_keyword == b.off_keyword},
      {"ply", a.ply == b.ply},
  };
  for (const auto& [member, equal] : same)
    if (!equal) return member;
  return a == b ? "" : "positions, texcoords or normals (compared by bits)";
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
  if (!(again == m))
    return ::testing::AssertionFailure() << name << ": re-read differs in " << first_difference(m, again);
  if (write_mesh(again) != written) return ::testing::AssertionFailure() << name << ": second write differs";
  return ::testing::AssertionSuccess();
}

}  // namespace mvcs::core::test
