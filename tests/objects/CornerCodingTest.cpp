#include "objects/CornerCoding.h"

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "objects/CorruptObject.h"
#include "objects/MeshRecordCodec.h"
#include "objects/MeshSnapshot.h"
#include "tests/SharedData.h"

namespace mvcs::objects {
namespace {

std::vector<uint32_t> round_trip(const std::vector<uint32_t>& corners, CornerCoding coding, size_t* bytes = nullptr) {
  ByteWriter w;
  write_corner_vertices(w, corners, coding);
  std::string s = w.take();
  if (bytes) *bytes = s.size();
  ByteReader r(s, "corners");
  std::vector<uint32_t> out = {7};  // appends after what is there
  read_corner_vertices(r, corners.size(), coding, out);
  r.expect_done();
  return std::vector<uint32_t>(out.begin() + 1, out.end());
}

TEST(CornerCoding, EveryModeReadsBackExactly) {
  std::mt19937 rng(11);
  std::vector<std::vector<uint32_t>> streams = {{}, {0}, {5}, {0xFFFFFFFEu, 0, 0xFFFFFFFEu}};
  for (int t = 0; t < 300; ++t) {
    std::vector<uint32_t> s;
    const int n = int(rng() % 400);
    uint32_t spread = 1u << (rng() % 31);
    for (int i = 0; i < n; ++i) {
      switch (rng() % 4) {
        case 0: s.push_back(uint32_t(s.size())); break;                     // fresh, in order
        case 1: if (!s.empty()) { s.push_back(s[s.size() - 1 - rng() % std::min<size_t>(s.size(), 70)]); break; }
          [[fallthrough]];
        default: s.push_back(uint32_t(rng() % spread));                      // anywhere
      }
    }
    streams.push_back(s);
  }
  for (const auto& s : streams) {
    EXPECT_EQ(round_trip(s, CornerCoding::Delta), s);
    EXPECT_EQ(round_trip(s, CornerCoding::Window), s);
  }
}

// The coding that matters: real meshes' faces, far smaller than the Delta coding where
// faces come in a mesh-local order, and never much larger where they do not.
TEST(CornerCoding, RealMeshesReadBackAndShrink) {
  for (const char* name : {"meshes/c3d_spot.obj", "meshes/c3d_teapot.obj", "meshes/c3d_horse.ply",
                           "meshes/c3d_nefertiti.obj", "meshes/igl_cube_40k.obj", "meshes/c3d_beast.obj"}) {
    core::Mesh m = test::load_mesh(name);
    size_t delta = 0, window = 0;
    ASSERT_EQ(round_trip(m.corner_vertices, CornerCoding::Delta, &delta), m.corner_vertices) << name;
    ASSERT_EQ(round_trip(m.corner_vertices, CornerCoding::Window, &window), m.corner_vertices) << name;
    EXPECT_LE(window, delta + delta / 2 + 1) << name;
  }
}

TEST(CornerCoding, MalformedBytesAreRejected) {
  auto read = [](std::string bytes, size_t n) {
    ByteReader r(bytes, "corners");
    std::vector<uint32_t> out;
    read_corner_vertices(r, n, CornerCoding::Window, out);
    return out;
  };
  EXPECT_THROW(read(std::string("\x03", 1), 0), CorruptObject);            // no such mode
  EXPECT_THROW(read(std::string("\x01\x02\x00", 3), 2), CorruptObject);    // two back, at the first corner
  EXPECT_THROW(read(std::string("\x01\x00\x50", 3), 2), CorruptObject);    // no such symbol
  EXPECT_THROW(read(std::string("\x01\x41", 2), 1), CorruptObject);        // escape without its value
  EXPECT_THROW(read(std::string("\x01\x41\x01", 3), 1), CorruptObject);    // escape below index 0
  EXPECT_EQ(read(std::string("\x01\x00\x00\x01", 4), 3), (std::vector<uint32_t>{0, 1, 1}));
}

}  // namespace
}  // namespace mvcs::objects
