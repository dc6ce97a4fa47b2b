// Attribute-only edits end to end (core/matching/ElementChange.h): a face colour, a
// vertex colour and a texcoord sign, through `mvcs diff`, `mvcs merge-file` and
// `mvcs merge`. One branch changes one element's value, the other adds an unrelated
// triangle: diff must report the change, and both merges must keep it. Values compare
// by value, so a texcoord written as -0 instead of 0 is no change at all.
#include <gtest/gtest.h>

#include <array>
#include <map>
#include <sstream>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

constexpr int kGrid = 4;  // cells per side; vertex (i, j) is number j * (kGrid + 1) + i

// A (kGrid x kGrid) grid of triangles in z = 0 as an ASCII PLY. With `face_red`, faces
// carry a `red` property (10, or the value in face_red_at); with `vertex_rgb`, vertices
// carry red, green, blue (10 20 30, or red from vertex_red_at). `extra` appends one
// triangle on a new vertex beyond the grid's far corner.
struct PlyGrid {
  bool face_red = false, vertex_rgb = false, extra = false;
  std::map<int, int> face_red_at, vertex_red_at;

  std::string text() const {
    std::vector<std::array<double, 3>> v;
    for (int j = 0; j <= kGrid; ++j)
      for (int i = 0; i <= kGrid; ++i) v.push_back({double(i), double(j), 0});
    std::vector<std::array<int, 3>> f;
    auto id = [](int i, int j) { return j * (kGrid + 1) + i; };
    for (int j = 0; j < kGrid; ++j)
      for (int i = 0; i < kGrid; ++i) {
        f.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        f.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    if (extra) {
      v.push_back({kGrid + 1.0, kGrid - 0.5, 0});
      f.push_back({id(kGrid, kGrid - 1), int(v.size() - 1), id(kGrid, kGrid)});
    }
    std::ostringstream s;
    s << "ply\nformat ascii 1.0\nelement vertex " << v.size() << "\nproperty float x\nproperty float y\nproperty float z\n";
    if (vertex_rgb) s << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    s << "element face " << f.size() << "\nproperty list uchar int vertex_indices\n";
    if (face_red) s << "property uchar red\n";
    s << "end_header\n";
    for (size_t k = 0; k < v.size(); ++k) {
      s << v[k][0] << " " << v[k][1] << " " << v[k][2];
      if (vertex_rgb) s << " " << (vertex_red_at.count(int(k)) ? vertex_red_at.at(int(k)) : 10) << " 20 30";
      s << "\n";
    }
    for (size_t k = 0; k < f.size(); ++k) {
      s << "3 " << f[k][0] << " " << f[k][1] << " " << f[k][2];
      if (face_red) s << " " << (face_red_at.count(int(k)) ? face_red_at.at(int(k)) : 10);
      s << "\n";
    }
    return s.str();
  }
};

// An ASCII PLY as the test reads it back: positions, per-vertex extra values, faces as
// corner lists with their extra values.
struct ReadPly {
  std::vector<std::array<double, 3>> positions;
  std::vector<std::vector<double>> vertex_values;
  std::vector<std::vector<int>> faces;
  std::vector<std::vector<double>> face_values;
};

ReadPly read_ascii_ply(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  size_t nv = 0, nf = 0, vprops = 0, fprops = 0;
  std::string element;
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream l(line);
    std::string word;
    l >> word;
    if (word == "element") l >> element >> (element == "vertex" ? nv : nf);
    if (word == "property" && line.find(" list ") == std::string::npos) ++(element == "vertex" ? vprops : fprops);
  }
  ReadPly p;
  for (size_t k = 0; k < nv; ++k) {
    std::vector<double> vals(vprops);
    for (double& x : vals) in >> x;
    p.positions.push_back({vals[0], vals[1], vals[2]});
    p.vertex_values.emplace_back(vals.begin() + 3, vals.end());
  }
  for (size_t k = 0; k < nf; ++k) {
    int n = 0;
    in >> n;
    std::vector<int> corners(static_cast<size_t>(n));
    for (int& c : corners) in >> c;
    std::vector<double> vals(fprops);
    for (double& x : vals) in >> x;
    p.faces.push_back(corners);
    p.face_values.push_back(vals);
  }
  return p;
}

// The `red` of the face whose corners are at these grid positions (any rotation), or -1.
double red_of_face_at(const ReadPly& p, const std::vector<std::array<double, 3>>& corners) {
  for (size_t f = 0; f < p.faces.size(); ++f) {
    const auto& c = p.faces[f];
    if (c.size() != corners.size()) continue;
    for (size_t r = 0; r < c.size(); ++r) {
      bool same = true;
      for (size_t k = 0; k < c.size() && same; ++k) same = p.positions[size_t(c[(k + r) % c.size()])] == corners[k];
      if (same) return p.face_values[f].at(0);
    }
  }
  return -1;
}

double red_of_vertex_at(const ReadPly& p, const std::array<double, 3>& at) {
  for (size_t v = 0; v < p.positions.size(); ++v)
    if (p.positions[v] == at) return p.vertex_values[v].at(0);
  return -1;
}

// base, ours and theirs written to the harness's io directory; returns it.
fs::path write_triple(CliHarness& h, const std::string& ext, const std::string& base, const std::string& ours,
                      const std::string& theirs) {
  fs::path dir = h.io() / "triple";
  write_whole_file(dir / ("base" + ext), base);
  write_whole_file(dir / ("ours" + ext), ours);
  write_whole_file(dir / ("theirs" + ext), theirs);
  return dir;
}

CliResult merge_file(CliHarness& h, const fs::path& dir, const std::string& ext) {
  return h.run({"merge-file", (dir / ("base" + ext)).string(), (dir / ("ours" + ext)).string(),
                (dir / ("theirs" + ext)).string(), "-o", (dir / ("out" + ext)).string()});
}

// Commits base on main, ours on main and theirs on branch `other`, then merges `other`.
CliResult merge_branches(CliHarness& h, const fs::path& dir, const std::string& ext) {
  const std::string path = "part" + ext;
  h.copy_in(dir / ("base" + ext), path);
  h.must({"add", path});
  h.must({"commit", "-q", "-m", "base"});
  h.must({"branch", "other"});
  h.copy_in(dir / ("ours" + ext), path);
  h.must({"commit", "-q", "-a", "-m", "ours"});
  h.must({"switch", "-q", "other"});
  h.copy_in(dir / ("theirs" + ext), path);
  h.must({"commit", "-q", "-a", "-m", "theirs"});
  h.must({"switch", "-q", "main"});
  return h.run({"merge", "other"});
}

const std::vector<std::array<double, 3>> kFirstFace{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};  // face 0

// The triple of these tests: ours sets element 0 of `values` (face or vertex reds) to 99,
// theirs adds the extra triangle.
fs::path recolour_triple(CliHarness& h, const PlyGrid& base, std::map<int, int> PlyGrid::*values) {
  PlyGrid ours = base, theirs = base;
  (ours.*values)[0] = 99;
  theirs.extra = true;
  return write_triple(h, ".ply", base.text(), ours.text(), theirs.text());
}

// The two files hold one mesh by value: diff finds nothing, or only that the files
// differ in spelling or element order (issue 13: "formatting only", "vertex order
// changed", exit 1).
void expect_same_mesh(CliHarness& h, const fs::path& a, const fs::path& b) {
  CliResult d = h.run({"diff", "--no-index", a.string(), b.string(), "--json"});
  ASSERT_NE(d.exit, kExitError) << d.describe();
  if (d.exit == kExitNo) EXPECT_NE(Json::parse(d.out).value("same_mesh", ""), "") << d.out;
}

// `mvcs diff --no-index A B --json`, expecting `exit`.
Json diff_json(CliHarness& h, const fs::path& a, const fs::path& b, int exit) {
  CliResult d = h.run({"diff", "--no-index", a.string(), b.string(), "--json"});
  EXPECT_EQ(d.exit, exit) << d.describe();
  return Json::parse(d.out);
}

TEST(ElementChangeCli, FaceColourChangeIsDiffedAndMergedFromEitherSide) {
  CliHarness h;
  h.init();
  PlyGrid base;
  base.face_red = true;
  fs::path dir = recolour_triple(h, base, &PlyGrid::face_red_at);

  Json j = diff_json(h, dir / "base.ply", dir / "ours.ply", kExitNo);  // a colour change is a difference
  EXPECT_EQ(j.at("faces_attributes_changed"), Json::parse("[[0,0]]"));
  EXPECT_EQ(j.at("faces_added").size(), 0u);
  EXPECT_EQ(j.at("faces_deleted").size(), 0u);
  EXPECT_EQ(j.at("vertices_attributes_changed").size(), 0u);

  CliResult m = merge_file(h, dir, ".ply");
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  ReadPly out = read_ascii_ply(read_whole_file(dir / "out.ply"));
  EXPECT_EQ(out.faces.size(), 2u * kGrid * kGrid + 1) << "theirs' triangle is added";
  EXPECT_EQ(red_of_face_at(out, kFirstFace), 99) << "ours' colour is kept";
  // Merged the other way round, theirs' colour is kept too.
  write_whole_file(dir / "swapped.ply", read_whole_file(dir / "theirs.ply"));
  m = h.run({"merge-file", (dir / "base.ply").string(), (dir / "swapped.ply").string(), (dir / "ours.ply").string(),
             "-o", (dir / "out2.ply").string()});
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  EXPECT_EQ(red_of_face_at(read_ascii_ply(read_whole_file(dir / "out2.ply")), kFirstFace), 99);

  m = merge_branches(h, dir, ".ply");
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  out = read_ascii_ply(h.read("part.ply"));
  EXPECT_EQ(out.faces.size(), 2u * kGrid * kGrid + 1);
  EXPECT_EQ(red_of_face_at(out, kFirstFace), 99) << "the merge commit keeps ours' colour";
  EXPECT_TRUE(h.status_clean());
  // And the repository's diff of the merge against theirs shows the colour.
  CliResult rd = h.run({"diff", "other", "HEAD"});
  EXPECT_EQ(rd.exit, kExitNo) << rd.describe();
  EXPECT_TRUE(contains(rd.out, "1 face with new attributes")) << rd.out;
}

TEST(ElementChangeCli, BothSidesRecolouringOneFaceDifferentlyConflicts) {
  CliHarness h;
  PlyGrid base;
  base.face_red = true;
  PlyGrid ours = base, theirs = base;
  ours.face_red_at[0] = 99;
  theirs.face_red_at[0] = 50;
  fs::path dir = write_triple(h, ".ply", base.text(), ours.text(), theirs.text());
  CliResult m = merge_file(h, dir, ".ply");
  EXPECT_EQ(m.exit, kExitNo) << m.describe();
  EXPECT_TRUE(contains(m.out, "CONFLICT 1")) << m.out;
  // The same colour on both sides is one edit, no conflict.
  write_whole_file(dir / "theirs.ply", ours.text());
  m = merge_file(h, dir, ".ply");
  EXPECT_EQ(m.exit, kExitOk) << m.describe();
  EXPECT_EQ(red_of_face_at(read_ascii_ply(read_whole_file(dir / "out.ply")), kFirstFace), 99);
}

TEST(ElementChangeCli, VertexColourChangeIsDiffedAndMerged) {
  CliHarness h;
  h.init();
  PlyGrid base;
  base.vertex_rgb = true;
  fs::path dir = recolour_triple(h, base, &PlyGrid::vertex_red_at);

  Json j = diff_json(h, dir / "base.ply", dir / "ours.ply", kExitNo);
  EXPECT_EQ(j.at("vertices_attributes_changed"), Json::parse("[[0,0]]"));
  EXPECT_EQ(j.at("vertices_moved").size(), 0u);
  EXPECT_EQ(j.at("faces_attributes_changed").size(), 0u);
  CliResult d = h.run({"diff", "--no-index", (dir / "base.ply").string(), (dir / "ours.ply").string()});
  EXPECT_TRUE(contains(d.out, "1 vertex with new attributes")) << d.out;

  CliResult m = merge_file(h, dir, ".ply");
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  ReadPly out = read_ascii_ply(read_whole_file(dir / "out.ply"));
  EXPECT_EQ(out.faces.size(), 2u * kGrid * kGrid + 1);
  EXPECT_EQ(red_of_vertex_at(out, {0, 0, 0}), 99);

  m = merge_branches(h, dir, ".ply");
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  out = read_ascii_ply(h.read("part.ply"));
  EXPECT_EQ(out.faces.size(), 2u * kGrid * kGrid + 1);
  EXPECT_EQ(red_of_vertex_at(out, {0, 0, 0}), 99);

  // Both sides recolouring the vertex differently conflicts.
  PlyGrid other = base;
  other.vertex_red_at[0] = 50;
  write_whole_file(dir / "theirs.ply", other.text());
  m = merge_file(h, dir, ".ply");
  EXPECT_EQ(m.exit, kExitNo) << m.describe();
}

// A grid OBJ with one texcoord per vertex (u = i / kGrid, v = j / kGrid); `first_u` is
// written as the first vertex's u, `extra` adds a triangle beyond the far corner.
std::string obj_grid(const std::string& first_u, bool extra) {
  std::ostringstream s;
  for (int j = 0; j <= kGrid; ++j)
    for (int i = 0; i <= kGrid; ++i) s << "v " << i << " " << j << " 0\n";
  if (extra) s << "v " << kGrid + 1 << " " << kGrid - 0.5 << " 0\n";
  for (int j = 0; j <= kGrid; ++j)
    for (int i = 0; i <= kGrid; ++i) s << "vt " << (i == 0 && j == 0 ? first_u : std::to_string(double(i) / kGrid)) << " " << double(j) / kGrid << "\n";
  auto id = [](int i, int j) { return j * (kGrid + 1) + i + 1; };
  auto corner = [](int v) { return std::to_string(v) + "/" + std::to_string(v); };
  for (int j = 0; j < kGrid; ++j)
    for (int i = 0; i < kGrid; ++i) {
      s << "f " << corner(id(i, j)) << " " << corner(id(i + 1, j)) << " " << corner(id(i + 1, j + 1)) << "\n";
      s << "f " << corner(id(i, j)) << " " << corner(id(i + 1, j + 1)) << " " << corner(id(i, j + 1)) << "\n";
    }
  if (extra) s << "f " << id(kGrid, kGrid - 1) << " " << (kGrid + 1) * (kGrid + 1) + 1 << " " << id(kGrid, kGrid) << "\n";
  return s.str();
}

TEST(ElementChangeCli, TexcoordSignIsNoChange) {
  CliHarness h;
  h.init();
  const std::string base = obj_grid("0", false), signed_zero = obj_grid("-0", false);
  ASSERT_NE(base, signed_zero);
  // ours writes -0 where base has 0; theirs moves that texcoord to 0.25.
  fs::path dir = write_triple(h, ".obj", base, signed_zero, obj_grid("0.25", false));

  // -0 and 0 are the same texcoord: the mesh is unchanged, only its file's spelling.
  Json same = diff_json(h, dir / "base.obj", dir / "ours.obj", kExitNo);
  EXPECT_EQ(same.at("same_mesh").get<std::string>(), "formatting only");
  EXPECT_EQ(same.at("faces_attributes_changed").size(), 0u);
  EXPECT_EQ(diff_json(h, dir / "base.obj", dir / "theirs.obj", kExitNo).at("faces_attributes_changed").size(), 2u)
      << "the two faces using it";

  // Ours changed nothing, so theirs' texcoord merges without a conflict.
  CliResult m = merge_file(h, dir, ".obj");
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  expect_same_mesh(h, dir / "out.obj", dir / "theirs.obj");
  m = merge_branches(h, dir, ".obj");
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  expect_same_mesh(h, h.path("part.obj"), dir / "theirs.obj");

  // And with the -0 on one side and a new triangle on the other, the merge is clean too.
  write_whole_file(dir / "theirs.obj", obj_grid("0", true));
  m = merge_file(h, dir, ".obj");
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  expect_same_mesh(h, dir / "out.obj", dir / "theirs.obj");
}

}  // namespace
}  // namespace mvcs::test
