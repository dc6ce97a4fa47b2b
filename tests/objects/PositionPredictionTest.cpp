#include "objects/PositionPrediction.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "objects/ByteWriter.h"
#include "objects/CorruptObject.h"
#include "objects/MeshDelta.h"
#include "objects/MeshRecordCodec.h"
#include "tests/SharedData.h"

namespace mvcs::objects {
namespace {

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::bit_cast<uint64_t>(a[i]) != std::bit_cast<uint64_t>(b[i])) return false;
  return true;
}

// Decodes what encode_predicted_positions() wrote into a copy of `m` whose positions are 0.
std::vector<double> read_back(const core::Mesh& m, const std::string& bytes) {
  core::Mesh copy = m;
  std::fill(copy.positions.begin(), copy.positions.end(), 0.0);
  ByteReader r(bytes, "positions");
  decode_predicted_positions(r, copy);
  r.expect_done();
  return copy.positions;
}

// A first version of a real mesh: stored with predicted positions where they are smaller
// (the dense scans), never where they are not (the teapot's hand-made patches), and in
// every case read back bit for bit.
TEST(PositionPrediction, RealFirstVersionsReadBackBitForBitAndShrink) {
  struct Case {
    const char* name;
    bool predicted;
  };
  for (Case c : {Case{"meshes/c3d_stanford-bunny.obj", true}, Case{"meshes/c3d_nefertiti.obj", true},
                 Case{"meshes/igl_horse_quad.obj", true}, Case{"meshes/c3d_teapot.obj", false},
                 Case{"meshes/c3d_spot.obj", false}, Case{"meshes/c3d_horse.ply", false}}) {
    const core::Mesh m = test::load_mesh(c.name);
    const MeshDelta d = compute_delta(nullptr, m, std::nullopt, 0);
    const std::string bytes = encode_delta(d);
    EXPECT_EQ(read_delta_summary(bytes).predicted_positions, c.predicted) << c.name;
    const MeshDelta back = decode_delta(bytes);
    EXPECT_TRUE(same_bits(back.added.positions, m.positions)) << c.name;
    EXPECT_EQ(back, d) << c.name;
    if (c.predicted) {
      ByteWriter delta;
      MeshRecordCodec::write_positions(delta, m, {});
      const auto predicted = encode_predicted_positions(m);
      ASSERT_TRUE(predicted) << c.name;
      EXPECT_LT(predicted->size(), delta.size() * 9 / 10) << c.name;
    }
  }
}

// Random height fields (where prediction pays) in decimals of mixed precision and sign,
// their faces listed in a shuffled order and mixed with every odd kind of face (2-gons,
// repeated corners, n-gons, faces across the grid): what is written reads back exactly.
TEST(PositionPrediction, RandomMeshesReadBackExactly) {
  std::mt19937 rng(23);
  int predicted = 0;
  for (int t = 0; t < 200; ++t) {
    core::Mesh m;
    const uint32_t w = 2 + rng() % 30, h = 2 + rng() % 30, n = w * h;
    const int digits = int(rng() % 7);
    const double scale = std::pow(10.0, digits), fx = 0.05 + (rng() % 100) / 200.0;
    auto decimal = [&](double x) { return std::round(x * scale) / scale; };
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        m.positions.push_back(decimal(x - 10.0));
        m.positions.push_back(decimal(y * 0.5 - 3.0));
        m.positions.push_back(decimal(std::sin(x * fx) * std::cos(y * fx) * 4.0));
      }
    std::vector<std::vector<uint32_t>> faces;
    for (uint32_t y = 0; y + 1 < h; ++y)
      for (uint32_t x = 0; x + 1 < w; ++x) {
        const uint32_t a = y * w + x, b = a + 1, c = a + w + 1, d = a + w;
        if (rng() % 2) faces.push_back({a, b, c, d});
        else faces.insert(faces.end(), {{a, b, c}, {a, c, d}});
      }
    for (uint32_t extra = rng() % 20; extra > 0; --extra) {
      std::vector<uint32_t> f(2 + rng() % 6);
      for (auto& v : f) v = rng() % n;
      if (rng() % 3 == 0) f[1] = f[0];
      faces.push_back(f);
    }
    if (rng() % 2) std::shuffle(faces.begin(), faces.end(), rng);
    for (const auto& f : faces) {
      m.corner_vertices.insert(m.corner_vertices.end(), f.begin(), f.end());
      m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
    }
    if (const auto bytes = encode_predicted_positions(m)) {
      ++predicted;
      EXPECT_TRUE(same_bits(read_back(m, *bytes), m.positions)) << t;
    }
    const MeshDelta d = compute_delta(nullptr, m, std::nullopt, 0);
    EXPECT_TRUE(same_bits(decode_delta(encode_delta(d)).added.positions, m.positions)) << t;
  }
  EXPECT_GT(predicted, 20);  // 38 of 200: a regular grid's x and y are the delta coding's best case
}

// Values the decimal domain cannot hold in one power of ten are left to the delta coding.
TEST(PositionPrediction, ValuesWithoutACommonDecimalFormAreNotPredicted) {
  core::Mesh m = test::load_mesh("meshes/c3d_stanford-bunny.obj");
  ASSERT_TRUE(encode_predicted_positions(m));
  for (double odd : {-0.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(), 1e-30,
                     0.1234567890123456}) {
    core::Mesh o = m;
    o.positions[7] = odd;
    EXPECT_FALSE(encode_predicted_positions(o)) << odd;
    const MeshDelta d = compute_delta(nullptr, o, std::nullopt, 0);
    EXPECT_TRUE(same_bits(decode_delta(encode_delta(d)).added.positions, o.positions)) << odd;
  }
  core::Mesh f = m;
  f.positions_are_float32 = true;
  EXPECT_FALSE(encode_predicted_positions(f));
}

// Malformed bytes raise CorruptObject: cut short, a residual that leaves the 17-digit
// range, an exponent out of range, a face naming a vertex past the block.
TEST(PositionPrediction, MalformedBytesAreCorruptNotUndefined) {
  const core::Mesh m = test::load_mesh("meshes/c3d_stanford-bunny.obj");
  const auto bytes = encode_predicted_positions(m);
  ASSERT_TRUE(bytes);
  for (size_t cut : {size_t(0), size_t(1), bytes->size() / 2, bytes->size() - 1})
    EXPECT_THROW(read_back(m, bytes->substr(0, cut)), CorruptObject) << cut;
  ByteWriter huge;
  huge.svarint(-6);
  huge.svarint(int64_t(1) << 62);
  EXPECT_THROW(read_back(m, huge.bytes()), CorruptObject);
  ByteWriter exponent;
  exponent.svarint(100000);
  EXPECT_THROW(read_back(m, exponent.bytes()), CorruptObject);
  core::Mesh beyond = m;
  beyond.corner_vertices[5] = uint32_t(m.vertex_count());
  EXPECT_THROW(read_back(beyond, *bytes), CorruptObject);
  // A delta with a base may not claim them.
  std::string d = encode_delta(compute_delta(nullptr, m, std::nullopt, 0));
  ASSERT_EQ(uint8_t(d[0]) & 8, 8);
  d[0] = char(uint8_t(d[0]) | 1);
  EXPECT_THROW(decode_delta(d), CorruptObject);
}

}  // namespace
}  // namespace mvcs::objects
