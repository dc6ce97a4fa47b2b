#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>

#include "core/ObjFormat.h"
#include "tests/core/MeshTestSupport.h"

namespace mvcs::core {
namespace {

using test::round_trips;
using Ids = std::vector<uint32_t>;

Mesh obj(std::string_view text) { return read_obj(text, "t.obj"); }

// The ParseError a text raises (its line and message), or a failure.
ParseError obj_error(std::string_view text) {
  try {
    obj(text);
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError for:\n" << text;
  return ParseError("", 0, "");
}

TEST(ObjFormat, IndexFormsPerCorner) {
  Mesh m =
      obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"
          "vt 0 0\nvt 1 0\nvn 0 0 1\n"
          "f 1 2 3\n"
          "f 1/1 2/2 3/1\n"
          "f 1//1 2//1 4//1\n"
          "f 1/1/1 2 3//1 4/2\n");
  EXPECT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.texcoord_dim, 2);
  EXPECT_EQ(m.face_offsets, (Ids{0, 3, 6, 9, 13}));
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 0, 1, 2, 0, 1, 3, 0, 1, 2, 3}));
  EXPECT_EQ(m.corner_texcoords, (Ids{kNone, kNone, kNone, 0, 1, 0, kNone, kNone, kNone, 0, kNone, kNone, 1}));
  EXPECT_EQ(m.corner_normals, (Ids{kNone, kNone, kNone, kNone, kNone, kNone, 0, 0, 0, 0, kNone, 0, kNone}));
  EXPECT_TRUE(round_trips(m));
  EXPECT_EQ(write_obj(m).substr(write_obj(m).find("f 1/1/1")), "f 1/1/1 2 3//1 4/2\n");
}

TEST(ObjFormat, CornerAttributesAbsentWhenNoFaceHasThem) {
  Mesh m = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvn 0 0 1\nf 1 2 3\n");
  EXPECT_TRUE(m.corner_texcoords.empty());
  EXPECT_TRUE(m.corner_normals.empty());
  EXPECT_EQ(m.texcoord_count(), 1u);
  EXPECT_EQ(m.normal_count(), 1u);
  EXPECT_TRUE(round_trips(m));
}

TEST(ObjFormat, NegativeIndicesAreRelativeToWhatIsDefinedSoFar) {
  Mesh m = obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nf -3/-1 -2/-1 -1/-1\nv 5 5 5\nf -1 -2 -3 1\n");
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 3, 2, 1, 0}));
  EXPECT_EQ(m.corner_texcoords, (Ids{0, 0, 0, kNone, kNone, kNone, kNone}));
  EXPECT_TRUE(round_trips(m));
}

TEST(ObjFormat, ForwardReferencesAreAllowed) {
  Mesh m = obj("f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n");
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2}));
}

TEST(ObjFormat, BadIndicesAreErrorsWithTheirLine) {
  ParseError e = obj_error("v 0 0 0\nv 1 0 0\nf 1 2 0\n");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_NE(e.message().find("index 0"), std::string::npos) << e.what();

  e = obj_error("v 0 0 0\nf 1 2 3\n\n");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_NE(e.message().find("out of range"), std::string::npos) << e.what();

  e = obj_error("v 0 0 0\nv 0 0 0\nf 1 -3 2\n");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_NE(e.message().find("negative"), std::string::npos) << e.what();

  e = obj_error("v 0 0 0\nvt 0 0\nf 1/2 1/1 1/1\n");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_NE(e.message().find("texture coordinate index 2"), std::string::npos) << e.what();

  EXPECT_EQ(obj_error("v 0 0 0\nvn 0 0 1\nf 1//2 1 1\n").line(), 3u);
  EXPECT_EQ(obj_error("v 0 0 0\nf 1/ 1 1\n").line(), 2u);
  EXPECT_EQ(obj_error("v 0 0 0\nf 1/x 1 1\n").line(), 2u);
  EXPECT_EQ(obj_error("v 0 0 0\nf 1 1 99999999999999999999\n").line(), 2u);
  EXPECT_EQ(obj_error("v 0 0 0\nf\n").line(), 2u);
  EXPECT_EQ(obj_error("v 0 0 0\nl 1//1 1\n").line(), 2u);
}

TEST(ObjFormat, DegenerateFacesAndUnusedVerticesAreKept) {
  Mesh m = obj("v 0 0 0\nv 1 0 0\nv 2 2 2\nf 1\nf 1 2\nf 1 1 2\nf 1 1 2\n");
  EXPECT_EQ(m.vertex_count(), 3u);
  EXPECT_EQ(m.face_offsets, (Ids{0, 1, 3, 6, 9}));
  EXPECT_EQ(m.corner_vertices, (Ids{0, 0, 1, 0, 0, 1, 0, 0, 1}));
  EXPECT_TRUE(round_trips(m));
}

TEST(ObjFormat, VertexComponentsBecomeColumns) {
  Mesh w = obj("v 1 2 3 0.5\nv 4 5 6 1\n");
  ASSERT_EQ(w.vertex_columns.size(), 1u);
  EXPECT_EQ(w.vertex_columns[0].name, "w");
  EXPECT_EQ(w.vertex_columns[0].values, (std::vector<double>{0.5, 1}));
  EXPECT_TRUE(round_trips(w));

  Mesh rgb = obj("v 1 2 3 0.1 0.2 0.3\n");
  ASSERT_EQ(rgb.vertex_columns.size(), 3u);
  EXPECT_EQ(rgb.vertex_columns[2].name, "b");
  EXPECT_EQ(rgb.vertex_columns[2].type, ScalarType::Float64);
  EXPECT_TRUE(round_trips(rgb));

  Mesh rgba = obj("v 1 2 3 0.1 0.2 0.3 1\n");
  ASSERT_EQ(rgba.vertex_columns.size(), 4u);
  EXPECT_EQ(rgba.vertex_columns[3].name, "a");
  EXPECT_TRUE(round_trips(rgba));

  ParseError e = obj_error("v 1 2 3\nv 1 2 3 1 1 1\n");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_NE(e.message().find("mixed vertex components are not supported"), std::string::npos) << e.what();
  EXPECT_EQ(obj_error("v 1 2\n").line(), 1u);
  EXPECT_EQ(obj_error("v 1 2 3 4 5\n").line(), 1u);
  EXPECT_EQ(obj_error("v 1 2 3 4 5 6 7 8\n").line(), 1u);
}

TEST(ObjFormat, TexcoordDimensionComesFromTheFirst) {
  Mesh m = obj("vt 0.5\nvt 1\n");
  EXPECT_EQ(m.texcoord_dim, 1);
  EXPECT_EQ(m.texcoords, (std::vector<double>{0.5, 1}));
  EXPECT_TRUE(round_trips(m));
  Mesh m3 = obj("vt 0.5 1 0\n");
  EXPECT_EQ(m3.texcoord_dim, 3);
  EXPECT_TRUE(round_trips(m3));
  ParseError e = obj_error("vt 0 0\nvt 0 0 0\n");
  EXPECT_EQ(e.line(), 2u);
  EXPECT_NE(e.message().find("mixed texture coordinate"), std::string::npos);
  EXPECT_EQ(obj_error("vn 0 0\n").line(), 1u);
  EXPECT_EQ(obj_error("vt 0 0 0 0\n").line(), 1u);
}

TEST(ObjFormat, GroupingStatePerFace) {
  Mesh m =
      obj("mtllib a.mtl b.mtl\nmtllib c.mtl\n"
          "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
          "f 1 2 3\n"
          "o body\ng a b\nusemtl skin\ns 1\nf 1 2 3\n"
          "g\ns off\nf 1 2 3\n"
          "usemtl never used\nusemtl skin\nf 1 2 3\n");
  EXPECT_EQ(m.material_libraries, (std::vector<std::string>{"a.mtl", "b.mtl", "c.mtl"}));
  EXPECT_EQ(m.names, (std::vector<std::string>{"body", "a b", "skin", ""}));
  EXPECT_EQ(m.face_objects, (Ids{kNone, 0, 0, 0}));
  EXPECT_EQ(m.face_groups, (Ids{kNone, 1, 3, 3}));
  EXPECT_EQ(m.face_materials, (Ids{kNone, 2, 2, 2}));
  EXPECT_EQ(m.face_smoothing, (Ids{0, 1, 0, 0}));
  EXPECT_TRUE(round_trips(m));
}

TEST(ObjFormat, StateVectorsAreEmptyWithoutTheStatement) {
  Mesh m = obj("v 0 0 0\nf 1 1 1\n");
  EXPECT_TRUE(m.face_objects.empty());
  EXPECT_TRUE(m.face_groups.empty());
  EXPECT_TRUE(m.face_materials.empty());
  EXPECT_TRUE(m.face_smoothing.empty());
  EXPECT_TRUE(m.names.empty());
}

TEST(ObjFormat, StatementsAfterTheLastFaceStillCount) {
  Mesh m = obj("v 0 0 0\nf 1 1 1\no late\ng late\nusemtl late\ns 4\n");
  EXPECT_EQ(m.face_objects, (Ids{kNone}));
  EXPECT_EQ(m.face_groups, (Ids{kNone}));
  EXPECT_EQ(m.face_materials, (Ids{kNone}));
  EXPECT_EQ(m.face_smoothing, (Ids{0}));
  EXPECT_TRUE(m.names.empty());
  EXPECT_TRUE(round_trips(m));
}

TEST(ObjFormat, PolylinesNameAfterFaces) {
  Mesh m =
      obj("v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\n"
          "g wire\nl 1 2/1 3\n"
          "o thing\ng faces\nf 1 2 3\n"
          "l 3 1\n");
  ASSERT_EQ(m.polylines.size(), 2u);
  EXPECT_EQ(m.names, (std::vector<std::string>{"thing", "faces", "wire"}));
  EXPECT_EQ(m.polylines[0].vertices, (Ids{0, 1, 2}));
  EXPECT_EQ(m.polylines[0].texcoords, (Ids{kNone, 0, kNone}));
  EXPECT_EQ(m.polylines[0].object, kNone);
  EXPECT_EQ(m.polylines[0].group, 2u);
  EXPECT_TRUE(m.polylines[1].texcoords.empty());
  EXPECT_EQ(m.polylines[1].object, 0u);
  EXPECT_EQ(m.polylines[1].group, 1u);
  // The polyline without an object must be written before the face that sets one.
  EXPECT_TRUE(round_trips(m));

  Mesh first = obj("v 0 0 0\nvt 0 0\nl 1/1 1\nf 1/1 1 1\n");
  EXPECT_EQ(first.polylines[0].texcoords, (Ids{0, kNone}));
  EXPECT_EQ(first.corner_texcoords, (Ids{0, kNone, kNone}));
}

TEST(ObjFormat, CommentsAreKeptVerbatim) {
  Mesh m = obj("# Blender 3.4\n#\n   ####  x  \nv 0 0 0 # trailing\nf 1 1 1 #\ng name # c\n");
  EXPECT_EQ(m.comments, (std::vector<std::string>{" Blender 3.4", "", "###  x  ", " trailing", "", " c"}));
  EXPECT_EQ(m.positions, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(m.face_groups, (Ids{kNone}));
  EXPECT_TRUE(round_trips(m));
}

TEST(ObjFormat, UnsupportedStatements) {
  for (const char* s : {"cstype bspline\n", "curv 0 1 1 2\n", "p 1\n", "vp 0.5\n", "v1 2 3\n"}) {
    ParseError e = obj_error(std::string("v 0 0 0\n") + s);
    EXPECT_EQ(e.line(), 2u);
    EXPECT_NE(e.message().find("unsupported OBJ statement '"), std::string::npos) << e.what();
  }
  EXPECT_NE(obj_error("cstype bspline\n").message().find("'cstype'"), std::string::npos);
}

TEST(ObjFormat, LineContinuation) {
  Mesh m = obj("v 0 0 \\\n 0\nv 1 0 0\nv 0 1 0\nf 1 \\\r\n2 \\\n3\ng a\\\nb\n# comment \\\nf 1 2 3\n");
  EXPECT_EQ(m.vertex_count(), 3u);
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 0, 1, 2}));
  EXPECT_EQ(m.names, (std::vector<std::string>{"a b"}));
  EXPECT_EQ(obj_error("v 0 0 0\nf 1 \\\n 1 0\n").line(), 2u);
  Mesh lead = obj("\\\nv 1 2 3\n \\\n\\\n# joined comment\nv 4 5 6 \\");
  EXPECT_EQ(lead.positions, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(lead.comments, (std::vector<std::string>{" joined comment"}));
  // A name ending in a backslash is written so that it does not continue.
  Mesh b = obj("v 0 0 0\ng a\\ \nf 1 1 1\n");
  EXPECT_EQ(b.names, (std::vector<std::string>{"a\\"}));
  EXPECT_TRUE(round_trips(b));
}

TEST(ObjFormat, CrlfAndBomReadLikeLf) {
  std::string lf = "# c\nmtllib m.mtl\nv 1 2 3\nv 4 5 6\nvt 0 1\nusemtl m\ng a b\nf 1/1 2/1 1/1\n";
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  Mesh a = obj(lf);
  EXPECT_EQ(obj(crlf), a);
  EXPECT_EQ(obj("\xEF\xBB\xBF" + lf), a);
  EXPECT_EQ(obj("\xEF\xBB\xBF" + crlf), a);
}

TEST(ObjFormat, NulByteIsAnErrorWithItsLine) {
  ParseError e = obj_error(std::string("v 0 0 0\nv 1 0 0\nv 0 \0 0\n", 24));
  EXPECT_EQ(e.line(), 3u);
  EXPECT_NE(e.message().find("NUL"), std::string::npos);
}

TEST(ObjFormat, NumbersNanInfSignsAndExponents) {
  Mesh m = obj("v nan -nan INF\nv -inf +1.5 1e-5\nv -0 .5 5.\nv 1E+300 -2.22045e-016 +0\n");
  auto bits = [&](size_t i) { return std::bit_cast<uint64_t>(m.positions[i]); };
  EXPECT_TRUE(std::isnan(m.positions[0]));
  EXPECT_FALSE(std::signbit(m.positions[0]));
  EXPECT_TRUE(std::isnan(m.positions[1]));
  EXPECT_TRUE(std::signbit(m.positions[1]));
  EXPECT_EQ(m.positions[2], std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.positions[3], -std::numeric_limits<double>::infinity());
  EXPECT_EQ(m.positions[4], 1.5);
  EXPECT_EQ(m.positions[5], 1e-5);
  EXPECT_EQ(bits(6), 0x8000000000000000ull);
  EXPECT_EQ(m.positions[7], 0.5);
  EXPECT_EQ(m.positions[8], 5.0);
  EXPECT_EQ(m.positions[10], -2.22045e-16);
  EXPECT_EQ(bits(11), 0u);
  EXPECT_TRUE(round_trips(m));
  std::string w = write_obj(m);
  EXPECT_EQ(w.substr(0, w.find('\n')), "v nan -nan inf");

  EXPECT_NE(obj_error("v 1e999 0 0\n").message().find("out of the range"), std::string::npos);
  EXPECT_EQ(obj_error("v 1e-400 0 0\n").line(), 1u);
  EXPECT_EQ(obj_error("v 0x10 0 0\n").line(), 1u);
  EXPECT_EQ(obj_error("v 1e 0 0\n").line(), 1u);
  EXPECT_EQ(obj_error("v ++1 0 0\n").line(), 1u);
  EXPECT_EQ(obj_error("v 1,5 0 0\n").line(), 1u);
}

TEST(ObjFormat, ShortestRoundTripNumbers) {
  Mesh m = obj("v 0.1 0.30000000000000004 123456789012345678\nv 0.000001 1e21 -7\n");
  EXPECT_EQ(write_obj(m), "v 0.1 0.30000000000000004 123456789012345680\nv 1e-06 1e+21 -7\n");
}

TEST(ObjFormat, MegabyteLines) {
  std::string big = "v 0 0 0\nf";
  for (int i = 0; i < 300000; ++i) big += " 1";
  big += "\n#" + std::string(4 << 20, 'x') + "\n";
  Mesh m = obj(big);
  EXPECT_EQ(m.corner_count(), 300000u);
  ASSERT_EQ(m.comments.size(), 1u);
  EXPECT_EQ(m.comments[0].size(), size_t(4 << 20));
  EXPECT_TRUE(round_trips(m));
}

TEST(ObjFormat, EmptyFile) {
  Mesh m = obj("");
  EXPECT_EQ(m.vertex_count(), 0u);
  EXPECT_EQ(m.face_count(), 0u);
  EXPECT_TRUE(round_trips(m));
  EXPECT_TRUE(round_trips(obj("\n\n  \t\n")));
}

TEST(ObjFormat, WriterRefusesWhatObjCannotHold) {
  Mesh m = obj("v 0 0 0\nf 1 1 1\n");
  m.face_columns.push_back(Column{"nx", ScalarType::Float32, false, ScalarType::UInt8, {1.0}, {}});
  EXPECT_THROW(write_obj(m), std::invalid_argument);
  Mesh c = obj("v 0 0 0\n");
  c.vertex_columns.push_back(Column{"nx", ScalarType::Float64, false, ScalarType::UInt8, {1.0}, {}});
  EXPECT_THROW(write_obj(c), std::invalid_argument);
  Mesh r = obj("v 0 0 0\nf 1 1 1\n");
  r.corner_vertices[0] = 5;
  EXPECT_THROW(write_obj(r), std::invalid_argument);
}

}  // namespace
}  // namespace mvcs::core
