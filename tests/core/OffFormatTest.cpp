#include <gtest/gtest.h>

#include "core/OffFormat.h"
#include "tests/core/MeshTestSupport.h"

namespace mvcs::core {
namespace {

using test::round_trips;
using Ids = std::vector<uint32_t>;
using Values = std::vector<double>;

Mesh off(std::string_view text, const ReadOptions& options = {}) { return read_off(text, "t.off", options); }

ParseError off_error(std::string_view text, const ReadOptions& options = {}) {
  try {
    off(text, options);
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError for:\n" << text;
  return ParseError("", 0, "");
}

TEST(OffFormat, Basic) {
  Mesh m = off("OFF\n4 2 5\n 0.0 0.0 0.0\n 1.0 0.0 0.0\n 1.0 1.0 1.0\n 2.0 1.0 0.0\n 3  0 1 2\n 3  1 3 2\n");
  EXPECT_EQ(m.format, MeshFormat::Off);
  EXPECT_EQ(m.off_keyword, "OFF");
  EXPECT_EQ(m.header, "5");
  EXPECT_EQ(m.vertex_count(), 4u);
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 1, 3, 2}));
  EXPECT_TRUE(m.vertex_columns.empty());
  EXPECT_TRUE(m.face_columns.empty());
  EXPECT_TRUE(round_trips(m));
  EXPECT_EQ(write_off(m), "OFF\n4 2 5\n0 0 0\n1 0 0\n1 1 1\n2 1 0\n3 0 1 2\n3 1 3 2\n");
}

TEST(OffFormat, TokensMaySpanLinesAndCountsMayShareTheKeywordLine) {
  // Like igl_inspired_mesh_quads_Conjugate.off: one index per line.
  Mesh m = off("OFF 3 2 0\n0 0 0 1 0\n0\n0 1 0\n4 0\n1 \n2 \n\n0 \n1\n2\n");
  EXPECT_EQ(m.face_offsets, (Ids{0, 4, 5}));
  EXPECT_EQ(m.corner_vertices, (Ids{0, 1, 2, 0, 2}));
  EXPECT_TRUE(m.header.empty());
  EXPECT_TRUE(round_trips(m));
}

TEST(OffFormat, FacesOfAnySizeAndFaceColours) {
  Mesh m = off("OFF\n3 4 0\n0 0 0\n1 0 0\n0 1 0\n1 0\n2 0 1 255 0 0\n3 0 1 2 0.5 0.5 0.5 1\n0\n");
  EXPECT_EQ(m.face_offsets, (Ids{0, 1, 3, 6, 6}));
  ASSERT_EQ(m.face_columns.size(), 1u);
  const Column& c = m.face_columns[0];
  EXPECT_EQ(c.name, "color");
  EXPECT_TRUE(c.is_list);
  EXPECT_EQ(c.offsets, (Ids{0, 0, 3, 7, 7}));
  EXPECT_EQ(c.values, (Values{255, 0, 0, 0.5, 0.5, 0.5, 1}));
  EXPECT_TRUE(round_trips(m));
}

TEST(OffFormat, KeywordVariants) {
  Mesh c = off("COFF\n2 0 0\n0 0 0 255 128 0\n1 1 1 0 0 255\n");
  ASSERT_EQ(c.vertex_columns.size(), 3u);
  EXPECT_EQ(c.vertex_columns[0].name, "r");
  EXPECT_EQ(c.vertex_columns[1].values, (Values{128, 0}));
  EXPECT_TRUE(round_trips(c));

  Mesh c4 = off("COFF\n1 0 0\n0 0 0 0.1 0.2 0.3 0.4\n");
  ASSERT_EQ(c4.vertex_columns.size(), 4u);
  EXPECT_EQ(c4.vertex_columns[3].name, "a");
  EXPECT_TRUE(round_trips(c4));
  EXPECT_NE(off_error("COFF\n2 0 0\n0 0 0 1 1 1\n0 0 0 1 1 1 1\n").message().find("mixed vertex colours"),
            std::string::npos);
  EXPECT_EQ(off_error("COFF\n1 0 0\n0 0 0\n1 1 1\n").line(), 3u);

  Mesh n = off("NOFF\n1 0 0\n1 2 3\n0 0 1\n");
  ASSERT_EQ(n.vertex_columns.size(), 3u);
  EXPECT_EQ(n.vertex_columns[2].name, "nz");
  EXPECT_EQ(n.vertex_columns[2].values, (Values{1}));
  EXPECT_TRUE(round_trips(n));

  Mesh cn = off("CNOFF\n1 1 0\n1 2 3 0 0 1 9 8 7\n1 0\n");
  std::vector<std::string> names;
  for (const Column& col : cn.vertex_columns) names.push_back(col.name);
  EXPECT_EQ(names, (std::vector<std::string>{"nx", "ny", "nz", "r", "g", "b"}));
  EXPECT_EQ(cn.off_keyword, "CNOFF");
  EXPECT_TRUE(round_trips(cn));

  Mesh st4 = off("ST4OFF\n1 0 0\n1 2 3 4 0.25 0.75\n");
  names.clear();
  for (const Column& col : st4.vertex_columns) names.push_back(col.name);
  EXPECT_EQ(names, (std::vector<std::string>{"w", "s", "t"}));
  EXPECT_TRUE(round_trips(st4));

  Mesh stc = off("STCOFF\n1 0 0\n1 2 3 1 1 1 0.25 0.75\n");
  EXPECT_EQ(stc.vertex_columns.size(), 5u);
  EXPECT_TRUE(round_trips(stc));

  EXPECT_NE(off_error("nOFF\n3\n").message().find("nOFF"), std::string::npos);
  EXPECT_NE(off_error("OFF BINARY\n").message().find("binary OFF"), std::string::npos);
  EXPECT_EQ(off_error("PLY\n").line(), 1u);
  EXPECT_EQ(off_error("CCOFF\n0 0 0\n").line(), 1u);
}

TEST(OffFormat, CommentsAnywhere) {
  Mesh m =
      off("# before\nOFF # on the keyword line\n# between\n3 1 0\n0 0 0 # v0\n1 0 0\n0 1 0\n3 0 1 2 # face\n# end\n");
  EXPECT_EQ(m.comments,
            (std::vector<std::string>{" before", " on the keyword line", " between", " v0", " face", " end"}));
  EXPECT_TRUE(m.face_columns.empty());
  EXPECT_TRUE(round_trips(m));
}

TEST(OffFormat, Errors) {
  EXPECT_EQ(off_error("OFF\n2 1 0\n0 0 0\n1 1 1\n3 0 1 2\n").line(), 5u);   // index out of range
  EXPECT_EQ(off_error("OFF\n2 1 0\n0 0 0\n1 1 1\n3 0 1 -1\n").line(), 5u);  // negative index
  EXPECT_EQ(off_error("OFF\n2 1 0\n0 0 0\n1 1 1\n3 0 1\n").line(), 5u);     // truncated
  EXPECT_EQ(off_error("OFF\n1 0 0\n0 0 0\n1\n").line(), 4u);                // trailing data
  EXPECT_EQ(off_error("OFF\n1 0 0\n0 0 x\n").line(), 3u);
  EXPECT_EQ(off_error("OFF\n1 0\n").line(), 2u);
  EXPECT_EQ(off_error("").line(), 1u);
  ParseError e = off_error("OFF\n2147483648 1 0\n");
  EXPECT_NE(e.message().find("larger than"), std::string::npos) << e.what();
  e = off_error("OFF\n1000000 1000000 0\n0 0 0\n");
  EXPECT_NE(e.message().find("remaining"), std::string::npos) << e.what();
  ReadOptions generous;
  generous.max_elements = size_t(1) << 40;
  e = off_error("OFF\n2147483648 0 0\n0 0 0\n", generous);
  EXPECT_NE(e.message().find("remaining 7 bytes"), std::string::npos) << e.what();
  ReadOptions small;
  small.max_elements = 2;
  EXPECT_EQ(off_error("OFF\n3 0 0\n0 0 0\n0 0 0\n0 0 0\n", small).line(), 2u);
  EXPECT_EQ(off_error(std::string("OFF\n1 0 0\n0 0\0 0\n", 17)).line(), 3u);
}

TEST(OffFormat, CrlfAndBomReadLikeLf) {
  const std::string lf = "COFF\n# c\n3 1 12\n0 0 0 1 1 1\n1 0 0 1 1 1\n0 1 0 1 1 1\n3 0 1 2 1 0 0\n";
  std::string crlf;
  for (char c : lf) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  EXPECT_EQ(off(crlf), off(lf));
  EXPECT_EQ(off("\xEF\xBB\xBF" + crlf), off(lf));
}

TEST(OffFormat, WriterRefusesMismatchedColumns) {
  Mesh m = off("OFF\n1 0 0\n0 0 0\n");
  m.off_keyword = "COFF";
  EXPECT_THROW(write_off(m), std::invalid_argument);
  m.off_keyword = "XOFF";
  EXPECT_THROW(write_off(m), std::invalid_argument);
  Mesh t = off("OFF\n1 0 0\n0 0 0\n");
  t.normals = {0, 0, 1};
  EXPECT_THROW(write_off(t), std::invalid_argument);
}

}  // namespace
}  // namespace mvcs::core
