#include <gtest/gtest.h>

#include <bit>
#include <cmath>

#include "core/ByteOrder.h"
#include "core/StlFormat.h"
#include "tests/core/MeshTestSupport.h"

namespace mvcs::core {
namespace {

using test::round_trips;
using Ids = std::vector<uint32_t>;
using Values = std::vector<double>;

Mesh stl(std::string_view bytes) { return read_stl(bytes, "t.stl"); }

ParseError stl_error(std::string_view bytes) {
  try {
    stl(bytes);
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError";
  return ParseError("", 0, "");
}

struct Triangle {
  float n[3];
  float v[9];
  uint16_t attribute;
};

std::string binary_stl(const std::string& header80, const std::vector<Triangle>& tris, uint32_t count) {
  std::string s = header80;
  s.resize(80, '\0');
  char b[4];
  store<uint32_t>(b, count, false);
  s.append(b, 4);
  for (const Triangle& t : tris) {
    for (float f : t.n) store<float>(b, f, false), s.append(b, 4);
    for (float f : t.v) store<float>(b, f, false), s.append(b, 4);
    store<uint16_t>(b, t.attribute, false);
    s.append(b, 2);
  }
  return s;
}

const char* kAscii =
    "solid OpenSCAD_Model\n"
    "  facet normal -2.22045e-016 -1 0\n"
    "    outer loop\n"
    "      vertex 0 0 0\n"
    "      vertex 1 0 0\n"
    "      vertex 0 1 0\n"
    "    endloop\n"
    "  endfacet\n"
    "  FACET NORMAL 0 0 1\n"
    "    OUTER LOOP\n"
    "      VERTEX 1 0 0\n"
    "      VERTEX 1 1 0\n"
    "      VERTEX 0 1 0\n"
    "      VERTEX -0 0 0\n"
    "    ENDLOOP\n"
    "  ENDFACET\n"
    "endsolid OpenSCAD_Model\n";

TEST(StlFormat, AsciiWeldsIdenticalPositions) {
  Mesh m = stl(kAscii);
  EXPECT_EQ(m.format, MeshFormat::Stl);
  EXPECT_EQ(m.encoding, Encoding::Ascii);
  EXPECT_FALSE(m.positions_are_float32);
  EXPECT_EQ(m.header, "OpenSCAD_Model");
  EXPECT_EQ(m.vertex_count(), 5u);  // -0 is not 0
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 1, 3, 2, 4}));
  EXPECT_EQ(m.face_offsets, (Ids{0, 3, 7}));
  ASSERT_EQ(m.face_columns.size(), 3u);
  EXPECT_EQ(m.face_columns[0].name, "nx");
  EXPECT_EQ(m.face_columns[0].type, ScalarType::Float64);
  EXPECT_EQ(m.face_columns[0].values, (Values{-2.22045e-16, 0}));
  EXPECT_TRUE(round_trips(m));
}

TEST(StlFormat, AsciiCrlfBomAndNames) {
  std::string lf = kAscii, crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(stl(crlf), stl(lf));
  EXPECT_EQ(stl("\xEF\xBB\xBF" + crlf), stl(lf));
  EXPECT_EQ(stl("solid\nendsolid\n").header, "");
  Mesh spaced = stl("  solid  two words \nendsolid x\n");
  EXPECT_EQ(spaced.header, " two words ");
  EXPECT_TRUE(round_trips(spaced));
  EXPECT_TRUE(round_trips(stl("solid\nendsolid")));
}

TEST(StlFormat, AsciiErrors) {
  std::string a = kAscii;
  EXPECT_EQ(stl_error(a.substr(0, a.size() - 24)).line(), 16u);  // no endsolid
  EXPECT_EQ(stl_error(a + "solid again\nendsolid\n").line(), 18u);
  std::string two =
      "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 1 1\nendloop\nendfacet\nendsolid\n";
  EXPECT_EQ(stl_error(two).line(), 6u);
  EXPECT_EQ(stl_error("solid x\nfacet normal 0 0\nouter loop\n").line(), 3u);
  EXPECT_EQ(stl_error("solid x\nfacet normal 0 0 1e999\n").line(), 2u);
  EXPECT_EQ(stl_error("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0 0\n").line(), 4u);
  EXPECT_EQ(stl_error(std::string("solid x\n\0\n", 10)).line(), 2u);
}

TEST(StlFormat, BinaryKeepsHeaderBitsAndAttributes) {
  const float snan = std::bit_cast<float>(0x7F800001u);
  std::string header("binary\0with NULs", 16);
  std::vector<Triangle> tris = {
      {{0, 0, 1}, {0, 0, 0, 1, 0, 0, 0, 1, 0}, 0},
      {{snan, -0.0f, 1}, {1, 0, 0, 1, 1, 0, 0, 1, 0}, 0xBEEF},
      {{0, 0, 1}, {snan, 0, 0, -0.0f, 0, 0, 0, 0, 5}, 7},
  };
  std::string file = binary_stl(header, tris, 3);
  Mesh m = stl(file);
  EXPECT_EQ(m.encoding, Encoding::BinaryLittleEndian);
  EXPECT_TRUE(m.positions_are_float32);
  ASSERT_EQ(m.header.size(), 80u);
  EXPECT_EQ(m.header.substr(0, 16), header);
  EXPECT_EQ(m.vertex_count(), 7u);
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 1, 3, 2, 4, 5, 6}));
  ASSERT_EQ(m.face_columns.size(), 4u);
  EXPECT_EQ(m.face_columns[3].name, "attribute");
  EXPECT_EQ(m.face_columns[3].type, ScalarType::UInt16);
  EXPECT_EQ(m.face_columns[3].values, (Values{0, 0xBEEF, 7}));
  EXPECT_EQ(m.face_columns[0].type, ScalarType::Float32);
  EXPECT_TRUE(std::isnan(m.face_columns[0].values[1]));
  EXPECT_EQ(write_stl(m), file) << "binary STL written back byte for byte";
  EXPECT_TRUE(round_trips(m));
}

TEST(StlFormat, BinaryThatStartsWithSolidIsBinary) {
  std::vector<Triangle> tris = {{{0, 0, 1}, {0, 0, 0, 1, 0, 0, 0, 1, 0}, 0}};
  Mesh m = stl(binary_stl("solid exported by a CAD tool", tris, 1));
  EXPECT_EQ(m.encoding, Encoding::BinaryLittleEndian);
  EXPECT_EQ(m.face_count(), 1u);
}

TEST(StlFormat, BinaryCountMustMatchTheSize) {
  std::vector<Triangle> tris = {{{0, 0, 1}, {0, 0, 0, 1, 0, 0, 0, 1, 0}, 0}};
  ParseError e = stl_error(binary_stl("header", tris, 2));
  EXPECT_EQ(e.line(), 0u);
  EXPECT_NE(e.message().find("2 triangles = 184 bytes, the file has 134"), std::string::npos) << e.what();
  e = stl_error(binary_stl("solid but binary", tris, 0x80000000u));
  EXPECT_NE(e.message().find("2147483648 triangles"), std::string::npos) << e.what();
  EXPECT_NE(e.message().find("not ASCII STL"), std::string::npos) << e.what();
  EXPECT_NE(stl_error("short").message().find("too short"), std::string::npos);
  EXPECT_NE(stl_error(std::string(84, '\0') + "x").message().find("0 triangles = 84 bytes"), std::string::npos);
  EXPECT_EQ(stl(std::string(84, '\0')).face_count(), 0u);
}

TEST(StlFormat, WriterNeedsTrianglesForBinary) {
  Mesh m = stl(kAscii);
  m.encoding = Encoding::BinaryLittleEndian;
  EXPECT_THROW(write_stl(m), std::invalid_argument);
  Mesh t = stl(kAscii);
  t.vertex_columns.push_back(Column{"r", ScalarType::Float64, false, ScalarType::UInt8, Values(5, 0.0), {}});
  EXPECT_THROW(write_stl(t), std::invalid_argument);
}

TEST(StlFormat, SharedHistoriesWeldLikeTheirObjCompanions) {
  // Each STL version comes with an OBJ whose identical positions were merged.
  for (const char* history : {"prusa-i3_x-carriage", "mendel90_sturdy_x_carriage"}) {
    auto dir = test::shared_data() / "histories" / history;
    for (const char* v : {"0001", "0008"}) {
      Mesh s = stl(test::read_file(dir / (std::string(v) + ".stl")));
      Mesh o = read_mesh(test::read_file(dir / (std::string(v) + ".obj")), MeshFormat::Obj, "companion.obj");
      EXPECT_EQ(s.vertex_count(), o.vertex_count()) << history << " " << v;
      EXPECT_EQ(s.face_count(), o.face_count()) << history << " " << v;
      EXPECT_TRUE(round_trips(s, v));
    }
  }
}

}  // namespace
}  // namespace mvcs::core
