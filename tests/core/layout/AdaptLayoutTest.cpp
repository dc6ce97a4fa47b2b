#include "core/layout/AdaptLayout.h"

#include <gtest/gtest.h>

#include <deque>

#include "core/MeshFile.h"
#include "core/geometry/MeshBuilder.h"

namespace mvcs::core::layout {
namespace {

Mesh read(const std::string& bytes, MeshFormat f = MeshFormat::Obj) { return read_mesh(bytes, f, "test"); }

// A file with a comment, an irregular vertex line, a group statement and CRLF ends.
const std::string kObj =
    "# made by hand\r\n"
    "v 0.000000 0.000000 0.000000\r\n"
    "v  1.000000 0.000000 0.000000\r\n"  // an exception: two blanks
    "v 1.000000 1.000000 0.000000\r\n"
    "v 0.000000 1.000000 0.000000\r\n"
    "g top\r\n"
    "f 1 2 3\r\n"
    "f 1 3 4\r\n";

struct Built {
  Mesh mesh;
  RecordMap map;
};

template <class Edit>
Built build(const Mesh& from, Edit&& edit) {
  geometry::MeshBuilder b(from);
  edit(b);
  Built out{b.finish(geometry::MeshBuilder::Compaction::Unused), {}};
  for (uint32_t v = 0; v < from.vertex_count(); ++v) out.map.vertices.push_back(b.result_vertex(v));
  for (uint32_t f = 0; f < from.face_count(); ++f) out.map.faces.push_back(b.result_face(f));
  return out;
}

std::string adapted(const std::string& bytes, const Built& to) {
  Mesh from = read(bytes);
  auto l = adapt_layout(extract_layout(bytes, from), from, to.mesh, to.map);
  EXPECT_TRUE(l.has_value());
  std::string out = write_mesh(to.mesh, *l, LayoutFit::Adapted);
  EXPECT_EQ(read(out), to.mesh) << out;
  return out;
}

// Vertex v of `from` takes coordinate `axis` = value.
void move_vertex(geometry::MeshBuilder& b, const Mesh& from, uint32_t v, int axis, double value) {
  static thread_local std::deque<Mesh> keep;  // the builder reads its sources at finish()
  keep.push_back(from);
  keep.back().positions[3 * v + axis] = value;
  b.set_vertex(v, keep.back(), v);
}

TEST(AdaptLayout, KeptRecordsKeepTheirBytesAndPlace) {
  Mesh from = read(kObj);
  // A moved vertex, a removed face, an appended face on a new vertex.
  Built to = build(from, [&](geometry::MeshBuilder& b) {
    move_vertex(b, from, 3, 2, 0.5);
    b.remove_face(0);
    uint32_t v = b.add_vertex(geometry::Vec3{2, 0, 0});
    const uint32_t corners[3] = {1, v, 2};
    b.add_face(from, 0, corners);
  });
  EXPECT_EQ(adapted(kObj, to),
            "# made by hand\r\n"
            "v 0.000000 0.000000 0.000000\r\n"
            "v  1.000000 0.000000 0.000000\r\n"
            "v 1.000000 1.000000 0.000000\r\n"
            "v 0.000000 1.000000 0.500000\r\n"
            "v 2.000000 0.000000 0.000000\r\n"
            "g top\r\n"
            "f 1 3 4\r\n"
            "f 2 5 3\r\n");
}

TEST(AdaptLayout, AnExceptionOfAChangedRecordIsWrittenRegularly) {
  Mesh from = read(kObj);
  Built to = build(from, [&](geometry::MeshBuilder& b) { move_vertex(b, from, 1, 1, 0.25); });
  std::string out = adapted(kObj, to);
  EXPECT_NE(out.find("\r\nv 1.000000 0.250000 0.000000\r\n"), std::string::npos) << out;
}

TEST(AdaptLayout, RemovedVerticesRenumberTheFacesThatFollow) {
  const std::string bytes = "v 0 0 0\nv 9 9 9\nv 1 0 0\nv 0 1 0\nf 1 3 4\nf 2 3 4\n";
  Mesh from = read(bytes);
  Built to = build(from, [&](geometry::MeshBuilder& b) {
    b.remove_face(1);
    b.remove_vertex(1);
  });
  EXPECT_EQ(adapted(bytes, to), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
}

TEST(AdaptLayout, CountedHeadersAndVerbatimFilesAreNotCarriedOver) {
  const std::string off = "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  Mesh from = read(off, MeshFormat::Off);
  Built fewer = build(from, [](geometry::MeshBuilder& b) { b.remove_face(0); });
  EXPECT_FALSE(adapt_layout(extract_layout(off, from), from, fewer.mesh, fewer.map));
  Built same = build(from, [&](geometry::MeshBuilder& b) { move_vertex(b, from, 0, 0, 0.5); });
  auto l = adapt_layout(extract_layout(off, from), from, same.mesh, same.map);
  ASSERT_TRUE(l);
  EXPECT_EQ(write_mesh(same.mesh, *l, LayoutFit::Adapted), "OFF\n4 1 0\n0.5 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  FileLayout verbatim;
  verbatim.verbatim = true;
  verbatim.literals = {off};
  verbatim.items = {{Item::Kind::Literal, 0, 0}};
  EXPECT_FALSE(adapt_layout(verbatim, from, same.mesh, same.map));
}

TEST(AdaptLayout, AMapThatReordersKeptRecordsIsRefused) {
  Mesh from = read(kObj);
  Built to = build(from, [](geometry::MeshBuilder&) {});
  std::swap(to.map.faces[0], to.map.faces[1]);
  EXPECT_FALSE(adapt_layout(extract_layout(kObj, from), from, to.mesh, to.map));
}

}  // namespace
}  // namespace mvcs::core::layout
