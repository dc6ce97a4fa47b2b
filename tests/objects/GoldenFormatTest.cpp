// Freezes docs/format.md. The expected values of the hash tests were computed
// independently from the spec (Python's hashlib and struct); the snapshot bytes are
// frozen from the first implementation and must never change within format version 1.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/MeshFile.h"
#include "objects/ByteReader.h"
#include "objects/ByteWriter.h"
#include "objects/ContentHash.h"
#include "objects/MeshRecords.h"
#include "objects/MeshSnapshot.h"

namespace mvcs::objects {
namespace {

std::string hex(std::string_view bytes) {
  static const char* d = "0123456789abcdef";
  std::string s;
  for (unsigned char c : bytes) {
    s += d[c >> 4];
    s += d[c & 15];
  }
  return s;
}

std::string hex(const FaceHash& h) { return hex(std::string_view(reinterpret_cast<const char*>(h.data()), h.size())); }

const char* kTwoTriangles =
    "OFF\n4 2 5\n 0.0 0.0 0.0\n 1.0 0.0 0.0\n 1.0 1.0 1.0\n 2.0 1.0 0.0\n 3 0 1 2\n 3 1 3 2\n";

TEST(GoldenFormat, ObjectIdIsSha256OfTypedPrefixAndBytes) {
  EXPECT_EQ(hash_object(ObjectType::Blob, "hello").hex(),
            "126390d95696a34c5198cace31e370cb9fd14442e4607f17ed2e257f8480b7c7");
}

TEST(GoldenFormat, DecimalIsShortestMantissaAndExponent) {
  ByteWriter w;
  w.decimal(0.499);
  EXPECT_EQ(hex(w.bytes()), "06e607");  // zigzag(-3)+1 = 6; zigzag(499) = 998
  ByteWriter escape;
  escape.decimal(-0.0);
  EXPECT_EQ(hex(escape.bytes()), "000000000000000080");
}

TEST(GoldenFormat, DecimalRoundTripsEveryKindOfDouble) {
  for (double x : {0.0, -0.0, 1.0, -2.5, 0.1, 1e-300, 5e-324, 1.7976931348623157e308, 123456789.123456789,
                   std::nan(""), -std::numeric_limits<double>::infinity(), 3.14159265358979}) {
    ByteWriter w;
    w.decimal(x);
    ByteReader r(w.bytes(), "test");
    double y = r.decimal();
    EXPECT_EQ(std::bit_cast<uint64_t>(x), std::bit_cast<uint64_t>(y)) << x;
  }
}

TEST(GoldenFormat, FaceHashFollowsTheSpec) {
  core::Mesh m = core::read_mesh(kTwoTriangles, core::MeshFormat::Off, "two.off");
  ASSERT_EQ(m.face_count(), 2u);
  EXPECT_EQ(hex(face_hash(face_record(m, 0))), "d82b72be8d10ea7d236bfca396458f17");
  // Face 1 is (1,0,0) (2,1,0) (1,1,1); bytewise, 2.0's little-endian bits sort before
  // 1.0's, so its canonical rotation starts at (2,1,0).
  EXPECT_EQ(canonical_rotation(m, 1), 1u);
  EXPECT_EQ(hex(face_hash(face_record(m, 1))), "b8ce24b54f20a54fa5c6d64df0702d79");
}

TEST(GoldenFormat, FaceIdentityIgnoresRotationNotWinding) {
  core::Mesh a = core::read_mesh("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", core::MeshFormat::Off, "a");
  core::Mesh rotated = core::read_mesh("OFF\n3 1 0\n1 0 0\n0 1 0\n0 0 0\n3 2 0 1\n", core::MeshFormat::Off, "b");
  core::Mesh flipped = core::read_mesh("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 2 1\n", core::MeshFormat::Off, "c");
  EXPECT_EQ(face_record(a, 0), face_record(rotated, 0));
  EXPECT_NE(face_record(a, 0), face_record(flipped, 0));
  EXPECT_EQ(face_keys(a), face_keys(rotated));
}

TEST(GoldenFormat, CanonicalRotationOfLargeFacesWithRepeatsIsTheLeastAndFirst) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 300; ++trial) {
    size_t n = 17 + rng() % 40, distinct = 1 + rng() % 3, period = 1 + rng() % 4;
    std::string off = "OFF\n" + std::to_string(distinct) + " 1 0\n";
    for (size_t v = 0; v < distinct; ++v) off += std::to_string(v) + " 0 0\n";
    std::vector<uint32_t> seq(n);
    for (size_t i = 0; i < n; ++i) seq[i] = i < period ? uint32_t(rng() % distinct) : seq[i % period];
    off += std::to_string(n);
    for (uint32_t v : seq) off += " " + std::to_string(v);
    off += "\n";
    core::Mesh m = core::read_mesh(off, core::MeshFormat::Off, "t.off");
    // The direct definition: the first rotation whose corner records are least.
    auto rec = [&](size_t r) {
      std::string s;
      for (size_t k = 0; k < n; ++k) {
        double x = m.positions[3 * seq[(r + k) % n]];
        s.append(reinterpret_cast<const char*>(&x), 8);
      }
      return s;
    };
    size_t best = 0;
    for (size_t r = 1; r < n; ++r)
      if (rec(r) < rec(best)) best = r;
    ASSERT_EQ(canonical_rotation(m, 0), best) << off;
  }
}

TEST(GoldenFormat, SnapshotBytesAndContentIdAreFrozen) {
  core::Mesh m = core::read_mesh(kTwoTriangles, core::MeshFormat::Off, "two.off");
  std::string bytes = encode_snapshot(m);
  EXPECT_EQ(hex(bytes), "02000002034f464601350000000100000000000004000002060100010201000102010001000102010001000100010201010303000202010401");
  EXPECT_EQ(mesh_content_id(m).hex(), "da7637b27a5fc156ced214fd377411a180e591e47cdd401ba2131ad8c97cb736");
  EXPECT_EQ(decode_snapshot(bytes), m);
}

}  // namespace
}  // namespace mvcs::objects
