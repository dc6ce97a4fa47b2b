// Parse and write throughput of the OBJ reader on one large file.
//
// Usage: bench_obj_parse [PATH] [RUNS]
//   PATH defaults to ../shared/data/meshes/derived_ogre_subdiv1.obj, RUNS to 7.
// Reads the file into memory once, then times read_mesh and write_mesh RUNS times each
// and prints the median throughput in MB/s (10^6 bytes of OBJ text per second).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/MeshFile.h"

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mvcs::core;
  std::string path = argc > 1 ? argv[1] : MVCS_SHARED_DIR "/data/meshes/derived_ogre_subdiv1.obj";
  int runs = argc > 2 ? std::atoi(argv[2]) : 7;
  if (runs < 1) runs = 1;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::fprintf(stderr, "cannot open %s\n", path.c_str());
    return 1;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string bytes = ss.str();
  const MeshFormat format = format_from_path(path).value_or(MeshFormat::Obj);

  std::vector<double> read_s, write_s;
  Mesh mesh;
  std::string written;
  try {
    for (int i = 0; i < runs; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      mesh = read_mesh(bytes, format, path);
      read_s.push_back(seconds_since(t0));
    }
    for (int i = 0; i < runs; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      written = write_mesh(mesh);
      write_s.push_back(seconds_since(t0));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  const bool same = read_mesh(written, format, "written") == mesh;
  std::printf("file      %s (%.2f MB)\n", path.c_str(), bytes.size() / 1e6);
  std::printf("mesh      %zu vertices, %zu faces, %zu corners\n", mesh.vertex_count(), mesh.face_count(),
              mesh.corner_count());
  std::printf("read      %.1f MB/s (median of %d, %.1f ms)\n", bytes.size() / 1e6 / median(read_s), runs,
              median(read_s) * 1e3);
  std::printf("write     %.1f MB/s of output (%.2f MB, median of %d, %.1f ms)\n",
              written.size() / 1e6 / median(write_s), written.size() / 1e6, runs, median(write_s) * 1e3);
  std::printf("roundtrip %s\n", same ? "identical" : "DIFFERENT");
  return same ? 0 : 2;
}
