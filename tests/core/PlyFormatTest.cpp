#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>

#include "core/ByteOrder.h"
#include "core/PlyFormat.h"
#include "tests/core/MeshTestSupport.h"

namespace mvcs::core {
namespace {

using test::round_trips;
using Ids = std::vector<uint32_t>;
using Values = std::vector<double>;

Mesh ply(std::string_view bytes, const ReadOptions& options = {}) { return read_ply(bytes, "t.ply", options); }

ParseError ply_error(std::string_view bytes, const ReadOptions& options = {}) {
  try {
    ply(bytes, options);
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError";
  return ParseError("", 0, "");
}

// Binary data built field by field.
struct Bytes {
  bool big = false;
  std::string s;
  template <class T>
  Bytes& put(T v) {
    char b[sizeof(T)];
    store<T>(b, v, big);
    s.append(b, sizeof(T));
    return *this;
  }
};

const char* kAsciiAllTypes =
    "ply\n"
    "format ascii 1.0\n"
    "comment made by hand\n"
    "obj_info generator: test\n"
    "element vertex 3\n"
    "property float x\n"
    "property float32 y\n"
    "property float z\n"
    "property char c8\n"
    "property uint8 u8\n"
    "property short s16\n"
    "property ushort u16\n"
    "property int32 s32\n"
    "property uint u32\n"
    "property double d\n"
    "property list uchar float weights\n"
    "element face 2\n"
    "property list uchar int vertex_indices\n"
    "property uchar flags\n"
    "end_header\n"
    "0 0 0 -128 255 -32768 65535 -2147483648 4294967295 0.1 2 0.5 0.25\n"
    "1 0 0 127 0 32767 0 2147483647 0 -0 0\n"
    "0 1 nan 0 0 0 0 0 0 inf 1 1\n"
    "3 0 1 2 7\n"
    "4 0 1 2 2 0\n";

TEST(PlyFormat, AsciiAllTypesAndColumns) {
  Mesh m = ply(kAsciiAllTypes);
  EXPECT_EQ(m.format, MeshFormat::Ply);
  EXPECT_EQ(m.encoding, Encoding::Ascii);
  EXPECT_TRUE(m.positions_are_float32);
  EXPECT_EQ(m.comments, (std::vector<std::string>{"made by hand", "obj_info generator: test"}));
  ASSERT_EQ(m.vertex_columns.size(), 8u);
  EXPECT_EQ(m.vertex_columns[0].name, "c8");
  EXPECT_EQ(m.vertex_columns[0].type, ScalarType::Int8);
  EXPECT_EQ(m.vertex_columns[0].values, (Values{-128, 127, 0}));
  EXPECT_EQ(m.vertex_columns[5].values, (Values{4294967295.0, 0, 0}));
  EXPECT_EQ(m.vertex_columns[6].type, ScalarType::Float64);
  EXPECT_EQ(m.vertex_columns[6].values[0], 0.1);  // the double the text denotes
  EXPECT_TRUE(std::signbit(m.vertex_columns[6].values[1]));
  const Column& w = m.vertex_columns[7];
  EXPECT_TRUE(w.is_list);
  EXPECT_EQ(w.type, ScalarType::Float32);
  EXPECT_EQ(w.offsets, (Ids{0, 2, 2, 3}));
  EXPECT_EQ(w.values, (Values{0.5, 0.25, 1}));
  EXPECT_EQ(m.face_offsets, (Ids{0, 3, 7}));
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 0, 1, 2, 2}));
  ASSERT_EQ(m.face_columns.size(), 1u);
  EXPECT_EQ(m.face_columns[0].values, (Values{7, 0}));
  EXPECT_EQ(m.ply.vertex_properties.size(), 11u);
  EXPECT_EQ(m.ply.vertex_properties[1].name, "y");
  EXPECT_EQ(m.ply.face_properties[0].name, "vertex_indices");
  EXPECT_TRUE(std::isnan(m.positions[8]));
  EXPECT_TRUE(round_trips(m));

  // The same content in both binary encodings reads back identically.
  for (Encoding enc : {Encoding::BinaryLittleEndian, Encoding::BinaryBigEndian}) {
    Mesh b = m;  // every float32 value above is exactly a float
    b.encoding = enc;
    EXPECT_TRUE(round_trips(b));
  }
}

TEST(PlyFormat, AsciiFloatPropertiesHoldFloats) {
  // Stored meshes keep Float32 values as 32-bit floats, so ASCII must read them as floats.
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "property double d\nend_header\n";
  Mesh m = ply(head + "0.1 0.123456789 -0 0.1\n");
  EXPECT_EQ(m.positions[0], double(0.1f));
  EXPECT_EQ(m.positions[1], double(0.123456789f));
  EXPECT_TRUE(std::signbit(m.positions[2]));
  EXPECT_EQ(m.vertex_columns[0].values[0], 0.1);
  std::string w = write_ply(m);
  EXPECT_EQ(w.substr(w.find("end_header\n") + 11), "0.1 0.12345679 -0 0.1\n");
  EXPECT_TRUE(round_trips(m));
  EXPECT_NE(ply_error(head + "1e300 0 0 1e300\n").message().find("range of a float"), std::string::npos);
  EXPECT_EQ(ply(head + "0 0 0 1e300\n").vertex_columns[0].values[0], 1e300);
}

TEST(PlyFormat, AsciiIntegerPropertiesMustHoldIntegers) {
  std::string head =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\nproperty uchar "
      "u\nend_header\n";
  EXPECT_EQ(ply(head + "0 0 0 255.0\n").vertex_columns[0].values, (Values{255}));
  EXPECT_EQ(ply_error(head + "0 0 0 256\n").line(), 9u);
  EXPECT_EQ(ply_error(head + "0 0 0 1.5\n").line(), 9u);
  EXPECT_EQ(ply_error(head + "0 0 0 -1\n").line(), 9u);
  EXPECT_EQ(ply_error(head + "0 0 0 nan\n").line(), 9u);
  Mesh z = ply(head + "0 0 0 -0\n");
  EXPECT_FALSE(std::signbit(z.vertex_columns[0].values[0]));
  EXPECT_TRUE(round_trips(z));
  EXPECT_EQ(ply_error(head + "0 0 0 1 2\n").line(), 9u);    // trailing data
  EXPECT_EQ(ply_error(head + "0 0 0\n").line(), 3u);        // too short, known from the header
  EXPECT_EQ(ply_error(head + "0 0 0      \n").line(), 9u);  // truncated
}

TEST(PlyFormat, BinaryFloatBitsSurvive) {
  for (bool big : {false, true}) {
    Bytes d;
    d.big = big;
    const uint32_t snan = 0x7F800001u, qnan_payload = 0xFFC12345u, neg_zero = 0x80000000u;
    d.put(std::bit_cast<float>(snan)).put(std::bit_cast<float>(qnan_payload)).put(std::bit_cast<float>(neg_zero));
    d.put(1.5f).put(-2.0f).put(1e-45f);  // a subnormal
    d.put(uint8_t(3)).put(int32_t(0)).put(int32_t(1)).put(int32_t(1));
    std::string file = std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 1\nproperty list uchar int vertex_indices\nend_header\n" +
                       d.s;
    Mesh m = ply(file);
    EXPECT_EQ(m.encoding, big ? Encoding::BinaryBigEndian : Encoding::BinaryLittleEndian);
    EXPECT_TRUE(m.positions_are_float32);
    EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 1}));
    EXPECT_EQ(write_ply(m), file) << "binary PLY written back byte for byte";
    EXPECT_TRUE(round_trips(m));
  }
}

TEST(PlyFormat, PositionTypesAreKept) {
  Bytes d;
  d.put(int16_t(-3)).put(uint32_t(70000)).put(7.25);
  std::string file =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty short x\nproperty uint y\n"
      "property double z\nend_header\n" +
      d.s;
  Mesh m = ply(file);
  EXPECT_FALSE(m.positions_are_float32);
  EXPECT_EQ(m.positions, (Values{-3, 70000, 7.25}));
  EXPECT_EQ(m.ply.vertex_properties[0].type, ScalarType::Int16);
  EXPECT_EQ(write_ply(m), file);
  EXPECT_TRUE(round_trips(m));

  Mesh dbl =
      ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\nproperty double "
          "z\nend_header\n1 2 3\n");
  EXPECT_FALSE(dbl.positions_are_float32);
}

TEST(PlyFormat, FaceBeforeVertexAndVertexIndexName) {
  Mesh m =
      ply("ply\r\nformat ascii 1.0\r\nelement face 1\r\nproperty list ushort uint vertex_index\r\n"
          "element vertex 3\r\nproperty float z\r\nproperty float y\r\nproperty float x\r\nend_header\r\n"
          "3 2 1 0\r\n1 2 3\r\n4 5 6\r\n7 8 9\r\n");
  EXPECT_FALSE(m.ply.vertex_first);
  EXPECT_EQ(m.ply.face_properties[0].name, "vertex_index");
  EXPECT_EQ(m.ply.face_properties[0].count_type, ScalarType::UInt16);
  EXPECT_EQ(m.positions, (Values{3, 2, 1, 6, 5, 4, 9, 8, 7}));
  EXPECT_EQ(m.corner_vertices, (Ids{2, 1, 0}));
  EXPECT_TRUE(round_trips(m));
  EXPECT_EQ(write_ply(m).substr(0, 48), "ply\nformat ascii 1.0\nelement face 1\nproperty lis");
}

TEST(PlyFormat, TristripsBecomeTriangles) {
  Bytes d;
  d.put(int32_t(10));
  for (int32_t i : {0, 1, 2, 3, 3, 4, -1, 5, 6, 7}) d.put(i);
  std::string file =
      "ply\nformat binary_little_endian 1.0\nelement vertex 8\nproperty float x\nproperty float y\n"
      "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n" +
      std::string(8 * 12, '\0') + d.s;
  Mesh m = ply(file);
  // Strip 0 1 2 3 3 4: (0,1,2) (2,1,3) [2,3,3 skipped] [3,3,4 skipped]; strip 5 6 7: (5,6,7).
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 2, 1, 3, 5, 6, 7}));
  EXPECT_EQ(m.face_offsets, (Ids{0, 3, 6, 9}));
  ASSERT_EQ(m.ply.face_properties.size(), 1u);
  EXPECT_EQ(m.ply.face_properties[0], (PlyProperty{"vertex_indices", ScalarType::Int32, true, ScalarType::UInt8}));
  std::string w = write_ply(m);
  EXPECT_NE(w.find("element face 3\nproperty list uchar int vertex_indices\n"), std::string::npos);
  EXPECT_TRUE(round_trips(m));

  EXPECT_NE(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nproperty float z\n"
                      "element tristrips 1\nproperty list int int vertex_indices\nproperty int extra\nend_header\n")
                .message()
                .find("tristrips"),
            std::string::npos);
}

TEST(PlyFormat, HugeCountsAreRefusedBeforeAllocating) {
  const std::string head = "ply\nformat binary_little_endian 1.0\nelement vertex ";
  const std::string props = "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  ParseError e = ply_error(head + "2147483648" + props + std::string(24, '\0'));
  EXPECT_NE(e.message().find("larger than"), std::string::npos) << e.what();
  e = ply_error(head + "1000000" + props + std::string(24, '\0'));
  EXPECT_NE(e.message().find("remaining"), std::string::npos) << e.what();
  ReadOptions generous;
  generous.max_elements = size_t(1) << 40;  // then only the bytes left can refuse 2^31
  e = ply_error(head + "2147483648" + props + std::string(24, '\0'), generous);
  EXPECT_NE(e.message().find("remaining 24 bytes"), std::string::npos) << e.what();
  ReadOptions small;
  small.max_elements = 1;
  EXPECT_EQ(ply_error(head + "2" + props + std::string(24, '\0'), small).line(), 3u);
  // A list count larger than the rest of the file.
  Bytes d;
  d.put(int32_t(0x7FFFFFFF));
  e = ply_error(
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list int int vertex_indices\nend_header\n" +
      d.s);
  EXPECT_NE(e.message().find("past the end"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("byte offset"), std::string::npos) << e.what();
}

TEST(PlyFormat, IndexAndStructureErrors) {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 1 1\n";
  EXPECT_TRUE(round_trips(ply(head + "3 0 1 1\n")));
  EXPECT_EQ(ply_error(head + "3 0 1 2\n").line(), 12u);
  EXPECT_EQ(ply_error(head + "3 0 -1 1\n").line(), 12u);
  EXPECT_NE(ply_error("ply\nformat ascii 1.0\nelement edge 1\nproperty int vertex1\nend_header\n1\n")
                .message()
                .find("unsupported PLY element 'edge'"),
            std::string::npos);
  EXPECT_EQ(
      ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\nend_header\n").line(),
      3u);
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float x\n").line(), 5u);
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\nproperty quad x\n").line(), 4u);
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement vertex 0\n").line(), 3u);  // no end_header
  EXPECT_EQ(ply_error("plyx\n").line(), 1u);
  EXPECT_EQ(ply_error("ply\nformat binary 1.0\n").line(), 2u);
  EXPECT_EQ(ply_error("ply\nformat ascii 1.0\nelement face 0\nproperty list float int vertex_indices\n").line(), 4u);

  Bytes d;
  d.put(1.0f).put(2.0f);  // cut inside the first vertex
  ParseError e = ply_error(
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n" +
      d.s);
  EXPECT_NE(e.message().find("remaining"), std::string::npos) << e.what();  // known from the header alone
}

TEST(PlyFormat, BinaryErrorsGiveByteOffsets) {
  Bytes d;
  d.put(0.0f).put(0.0f).put(0.0f).put(uint8_t(3)).put(int32_t(0)).put(int32_t(0)).put(int32_t(9));
  std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  ParseError e = ply_error(head + d.s);
  EXPECT_EQ(e.line(), 0u);
  EXPECT_NE(e.message().find("out of range"), std::string::npos);
  EXPECT_NE(e.message().find("byte offset " + std::to_string(head.size() + d.s.size())), std::string::npos) << e.what();
  EXPECT_NE(ply_error(head + d.s.substr(0, 20)).message().find("past the end"), std::string::npos);
  std::string valid = head + d.s.substr(0, 21) + std::string(4, '\0');
  EXPECT_EQ(ply(valid).corner_vertices, (Ids{0, 0, 0}));
  EXPECT_EQ(ply(valid + "\r\n").corner_vertices, (Ids{0, 0, 0}));
  EXPECT_NE(ply_error(valid + "xyz").message().find("unexpected data"), std::string::npos);
  // A fixed-size field cut off after a list used up the bytes.
  Bytes f;
  f.put(uint8_t(2)).put(int32_t(0)).put(int32_t(0)).put(0.0f);
  EXPECT_NE(ply_error("ply\nformat binary_little_endian 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                      "element vertex 1\nproperty float x\nproperty float y\nproperty float z\nend_header\n" +
                      f.s + "abcd")
                .message()
                .find("ends inside"),
            std::string::npos);
}

TEST(PlyFormat, CommentsRoundTrip) {
  Mesh m =
      ply("ply\nformat ascii 1.0\ncomment\ncomment  two\nobj_info\tx\ncomment obj_info y\nelement vertex 0\n"
          "property float x\nproperty float y\nproperty float z\nend_header\n");
  EXPECT_EQ(m.comments, (std::vector<std::string>{"", " two", "obj_info\tx", "obj_info y"}));
  EXPECT_TRUE(round_trips(m));
}

TEST(PlyFormat, WriterDerivesALayoutForOtherMeshes) {
  Mesh m;
  m.format = MeshFormat::Ply;
  m.encoding = Encoding::BinaryLittleEndian;
  m.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  m.face_offsets = {0, 3};
  m.corner_vertices = {0, 1, 2};
  std::string w = write_ply(m);
  EXPECT_NE(w.find("property double x\n"), std::string::npos);
  Mesh back = ply(w);
  EXPECT_EQ(back.positions, m.positions);
  EXPECT_EQ(back.corner_vertices, m.corner_vertices);
  EXPECT_TRUE(round_trips(back));
  m.texcoords = {0, 0};
  EXPECT_THROW(write_ply(m), std::invalid_argument);
}

TEST(PlyFormat, SharedMeshesInEveryEncoding) {
  for (const char* file : {"c3d_horse.ply", "c3d_igea.ply"}) {
    Mesh m = ply(test::read_file(test::shared_data() / "meshes" / file));
    EXPECT_GT(m.face_count(), 90000u) << file;
    for (Encoding enc : {Encoding::Ascii, Encoding::BinaryLittleEndian, Encoding::BinaryBigEndian}) {
      Mesh e = m;
      e.encoding = enc;
      EXPECT_TRUE(round_trips(e, file));
    }
  }
}

}  // namespace
}  // namespace mvcs::core
