#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/MeshFile.h"
#include "tests/core/MeshTestSupport.h"

namespace mvcs::core {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::round_trips;
using test::shared_data;

TEST(MeshFile, FormatFromPath) {
  EXPECT_EQ(format_from_path("a.obj"), MeshFormat::Obj);
  EXPECT_EQ(format_from_path("dir.v2/Model.PLY"), MeshFormat::Ply);
  EXPECT_EQ(format_from_path("C:\\x\\y.Off"), MeshFormat::Off);
  EXPECT_EQ(format_from_path("/tmp/part.tar.stl"), MeshFormat::Stl);
  EXPECT_EQ(format_from_path("model.obj/readme"), std::nullopt);
  EXPECT_EQ(format_from_path("model.objx"), std::nullopt);
  EXPECT_EQ(format_from_path(".obj"), std::nullopt);
  EXPECT_EQ(format_from_path("obj"), std::nullopt);
  EXPECT_EQ(format_from_path(""), std::nullopt);
}

TEST(MeshFile, SniffFormat) {
  EXPECT_EQ(sniff_format("ply\nformat ascii 1.0\n"), MeshFormat::Ply);
  EXPECT_EQ(sniff_format("ply\r\nformat ascii 1.0\r\n"), MeshFormat::Ply);
  EXPECT_EQ(sniff_format("OFF\n0 0 0\n"), MeshFormat::Off);
  EXPECT_EQ(sniff_format("# comment\nCNOFF 1 0 0\n"), MeshFormat::Off);
  EXPECT_EQ(sniff_format("solid x\nendsolid x\n"), MeshFormat::Stl);
  EXPECT_EQ(sniff_format("# Blender\nmtllib a.mtl\no x\nv 0 0 0\n"), MeshFormat::Obj);
  EXPECT_EQ(sniff_format("\xEF\xBB\xBFv 0 0 0\n"), MeshFormat::Obj);
  EXPECT_EQ(sniff_format(std::string(84, '\0')), MeshFormat::Stl);
  EXPECT_EQ(sniff_format("hello world\n"), std::nullopt);
  EXPECT_EQ(sniff_format("# only a comment\n"), std::nullopt);
  EXPECT_EQ(sniff_format(""), std::nullopt);
  for (const char* f :
       {"c3d_horse.ply", "c3d_igea.ply", "c3d_homer.off", "igl_cube.off", "c3d_beetle.obj", "c3d_spot.obj"})
    EXPECT_EQ(sniff_format(read_file(shared_data() / "meshes" / f)), format_from_path(f)) << f;
  EXPECT_EQ(sniff_format(read_file(shared_data() / "histories/prusa-i3_x-carriage/0008.stl")), MeshFormat::Stl);
  EXPECT_EQ(sniff_format(read_file(shared_data() / "histories/prusa-i3_x-carriage/0007.stl")), MeshFormat::Stl);
}

TEST(MeshFile, DispatchByFormat) {
  Mesh m = read_mesh("OFF\n1 0 0\n1 2 3\n", MeshFormat::Off, "x");
  EXPECT_EQ(m.format, MeshFormat::Off);
  EXPECT_EQ(write_mesh(m), "OFF\n1 0 0\n1 2 3\n");
  try {
    read_mesh("v 0 0 0\nf 1 2 3\n", MeshFormat::Obj, "named.obj");
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), "named.obj");
    EXPECT_EQ(e.line(), 2u);
    EXPECT_EQ(std::string(e.what()).substr(0, 12), "named.obj:2:");
  }
}

// Reads a file, checks the lossless round trip, and returns the mesh.
Mesh check_file(const fs::path& path) {
  std::optional<MeshFormat> format = format_from_path(path.string());
  EXPECT_TRUE(format.has_value()) << path;
  Mesh m;
  try {
    m = read_mesh(read_file(path), format.value_or(MeshFormat::Obj), path.string());
  } catch (const ParseError& e) {
    ADD_FAILURE() << e.what();
    return m;
  }
  EXPECT_TRUE(round_trips(m, path.filename().string())) << path;
  return m;
}

std::vector<fs::path> mesh_files(const fs::path& dir, size_t every = 1) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (format_from_path(e.path().string())) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<fs::path> sample;
  for (size_t i = 0; i < files.size(); i += every) sample.push_back(files[i]);
  if (every > 1 && !files.empty() && sample.back() != files.back()) sample.push_back(files.back());
  return sample;
}

TEST(MeshFileRoundTrip, SharedMeshes) {
  auto files = mesh_files(shared_data() / "meshes");
  EXPECT_GE(files.size(), 19u);
  for (const fs::path& f : files) check_file(f);
}

TEST(MeshFileRoundTrip, Histories) {
  size_t n = 0;
  for (const auto& dir : fs::directory_iterator(shared_data() / "histories"))
    for (const fs::path& f : mesh_files(dir.path())) check_file(f), ++n;
  EXPECT_GE(n, 50u);
}

TEST(MeshFileRoundTrip, BoxshipSample) {
  auto files = mesh_files(shared_data() / "workflows/boxship", 16);
  EXPECT_GE(files.size(), 20u);
  for (const fs::path& f : files) check_file(f);
}

TEST(MeshFileRoundTrip, ScoutTaskSample) {
  size_t n = 0;
  for (const auto& dir : fs::directory_iterator(shared_data() / "workflows/scout-task"))
    for (const fs::path& f : mesh_files(dir.path(), 29)) check_file(f), ++n;
  EXPECT_GE(n, 25u);
}

TEST(MeshFileRoundTrip, CrlfFilesEqualTheirLfForm) {
  for (const char* f : {"histories/prusa-i3_x-carriage/0007.stl", "histories/mendel90_sturdy_x_carriage/0011.stl"}) {
    std::string crlf = read_file(shared_data() / f), lf;
    ASSERT_NE(crlf.find("\r\n"), std::string::npos) << f;
    for (char c : crlf)
      if (c != '\r') lf += c;
    EXPECT_EQ(read_mesh(crlf, MeshFormat::Stl, f), read_mesh(lf, MeshFormat::Stl, f)) << f;
  }
}

TEST(MeshFileRoundTrip, WhatTheSharedFilesContain) {
  // Features the parsers must carry, as found in the shared data.
  Mesh beetle = check_file(shared_data() / "meshes/c3d_beetle.obj");
  EXPECT_EQ(beetle.material_libraries, (std::vector<std::string>{"VWBugMesh002.mtl"}));
  EXPECT_FALSE(beetle.face_objects.empty());
  Mesh igea = check_file(shared_data() / "meshes/c3d_igea.ply");
  EXPECT_EQ(igea.ply.face_properties.size(), 1u);  // tristrips became a face list
  Mesh cube = check_file(shared_data() / "meshes/igl_cube.off");
  EXPECT_EQ(cube.header, "12");  // the edge count
  Mesh quads = check_file(shared_data() / "meshes/igl_inspired_mesh_quads_Conjugate.off");
  EXPECT_EQ(quads.face_count(), 1633u);  // faces spread over several lines
  Mesh door = check_file(shared_data() / "histories/minetest_game_door_a/0001.obj");
  EXPECT_FALSE(door.corner_texcoords.empty());
  EXPECT_FALSE(door.corner_normals.empty());
  EXPECT_FALSE(door.face_smoothing.empty());
}

}  // namespace
}  // namespace mvcs::core
