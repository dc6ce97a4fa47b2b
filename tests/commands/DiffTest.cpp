// `mvcs diff` end to end: quality against edit_pair.py's known answers, every way of
// naming the two sides, the picture, git's external-diff protocol and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "core/MeshFile.h"
#include "core/geometry/Vec3.h"
#include "core/render/Image.h"
#include "core/render/Palette.h"
#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"
#include "tests/core/render/PaletteCounts.h"

namespace mvcs::test {
namespace {

// edit_pair.py's case KIND of MESH, scored by score_diff.py.
Json scored_case(CliHarness& h, const std::string& mesh, const std::string& kind, int seed, CliResult* diff = nullptr) {
  fs::path dir = h.io() / (mesh + "-" + kind);
  CliResult gen = h.run_program({python3(), shared_tool("edit_pair.py").string(), shared_data("meshes/" + mesh).string(),
                                 dir.string(), kind, std::to_string(seed)});
  EXPECT_EQ(gen.exit, 0) << gen.describe();
  CliResult d = h.run({"diff", "--no-index", "--json", (dir / "a.obj").string(), (dir / "b.obj").string()});
  EXPECT_NE(d.exit, kExitError) << d.describe();
  write_whole_file(dir / "diff.json", d.out);
  if (diff) *diff = d;
  CliResult s = h.run_program({python3(), shared_tool("score_diff.py").string(), (dir / "diff.json").string(),
                               (dir / "truth.json").string()});
  EXPECT_EQ(s.exit, 0) << s.describe();
  return Json::parse(s.out);
}

TEST(DiffQuality, EditPairsMeetTheTargets) {
  CliHarness h;
  for (const std::string mesh : {"c3d_spot.obj", "c3d_beetle.obj", "c3d_fandisk.obj"})
    for (const std::string kind : {"shuffle", "sculpt", "delete", "poke", "extrude", "sculpt+delete"}) {
      SCOPED_TRACE(mesh + " " + kind);
      CliResult d;
      Json r = scored_case(h, mesh, kind, 1, &d);
      EXPECT_GE(r.at("vertex_acc").get<double>(), 0.99);
      EXPECT_LE(r.at("spurious").get<double>(), 0.01);
      EXPECT_LE(r.at("missed").get<double>(), 0.02);
      EXPECT_GE(r.at("moved_recall").get<double>(), 0.97);
      if (kind == "shuffle") {
        EXPECT_EQ(d.exit, kExitNo) << "a shuffle is reported as such";
        Json j = Json::parse(d.out);
        EXPECT_EQ(j.at("same_mesh").get<std::string>(), "vertex order changed");
        EXPECT_EQ(j.at("faces_added").size(), 0u);
        EXPECT_EQ(j.at("vertices_moved").size(), 0u);
      } else {
        EXPECT_EQ(d.exit, kExitNo);
      }
      // The deletion changes the colours round one of fandisk's mirror twins, so the other
      // twin's colours name one face of b from two faces of a: no seed.
      if (kind == "sculpt+delete") EXPECT_EQ(r.at("missed").get<double>(), 0.0);
    }
}

TEST(DiffJson, HasExactlyTheDocumentedFields) {
  CliHarness h;
  CliResult d;
  scored_case(h, "c3d_suzanne.obj", "delete", 3, &d);
  Json j = Json::parse(d.out);
  for (const char* key : {"a", "b", "vertex_matches", "face_matches", "vertices_added", "vertices_deleted",
                          "vertices_moved", "faces_added", "faces_deleted", "faces_attributes_changed", "cost"})
    EXPECT_TRUE(j.contains(key)) << key;
  const size_t faces = static_cast<size_t>(j.at("a").at("faces").get<double>());
  EXPECT_EQ(faces, 500u);
  for (const char* key : {"unmatched", "geometric", "adjacency", "total"}) EXPECT_TRUE(j.at("cost").contains(key)) << key;
  EXPECT_NEAR(j.at("cost").at("total").get<double>(),
              j.at("cost").at("unmatched").get<double>() + j.at("cost").at("geometric").get<double>() + j.at("cost").at("adjacency").get<double>(), 1e-6);
  // Every face of a is matched or deleted, never both, in a delete.
  EXPECT_EQ(j.at("face_matches").size() + j.at("faces_deleted").size(), faces);
}

class DiffRepoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    h.copy_shared("meshes/c3d_suzanne.obj", "head.obj");
    write_whole_file(h.path("notes.txt"), "first\n");
    h.must({"add", "head.obj", "notes.txt"});
    h.must({"commit", "-q", "-m", "first"});
    // Move one vertex: the first `v` line's x.
    std::string text = read_whole_file(h.path("head.obj"));
    auto v = text.find("\nv ") + 3;
    auto end = text.find(' ', v);
    text.replace(v, end - v, "5.0");
    write_whole_file(h.path("head.obj"), text);
  }
  CliHarness h;
};

TEST_F(DiffRepoTest, EachWayOfNamingTheSides) {
  CliResult wt = h.run({"diff"});
  EXPECT_EQ(wt.exit, kExitNo) << wt.describe();
  EXPECT_TRUE(contains(wt.out, "head.obj: +0 faces, -0 faces, 1 vertex moved")) << wt.out;
  EXPECT_FALSE(contains(wt.out, "notes.txt"));

  EXPECT_EQ(h.run({"diff", "--cached"}).exit, kExitOk) << "nothing staged yet";
  EXPECT_EQ(h.run({"diff", "HEAD"}).exit, kExitNo);
  h.must({"add", "head.obj"});
  EXPECT_EQ(h.run({"diff"}).exit, kExitOk);
  CliResult cached = h.run({"diff", "--cached"});
  EXPECT_EQ(cached.exit, kExitNo);
  EXPECT_TRUE(contains(cached.out, "1 vertex moved")) << cached.out;

  write_whole_file(h.path("notes.txt"), "second version\n");
  h.must({"commit", "-q", "-a", "-m", "second"});
  for (const std::vector<std::string>& args : {std::vector<std::string>{"diff", "HEAD~1", "HEAD"},
                                               std::vector<std::string>{"diff", "HEAD~1..HEAD"}}) {
    CliResult r = h.run(args);
    EXPECT_EQ(r.exit, kExitNo) << r.describe();
    EXPECT_TRUE(contains(r.out, "head.obj: +0 faces, -0 faces, 1 vertex moved")) << r.out;
    EXPECT_TRUE(contains(r.out, "notes.txt: modified file (6 -> 15 bytes)")) << r.out;
  }
  CliResult limited = h.run({"diff", "HEAD~1", "HEAD", "--", "notes.txt"});
  EXPECT_FALSE(contains(limited.out, "head.obj")) << limited.out;
  EXPECT_EQ(h.run({"diff", "HEAD", "HEAD"}).exit, kExitOk);

  CliResult jr = h.run({"diff", "--json", "HEAD~1", "HEAD", "--", "head.obj"});
  ASSERT_EQ(jr.exit, kExitNo) << jr.describe();
  Json j = Json::parse(jr.out);
  ASSERT_EQ(j.at("files").size(), 1u);
  const Json& f = j.at("files").at(0);
  EXPECT_EQ(f.at("path").get<std::string>(), "head.obj");
  EXPECT_EQ(f.at("status").get<std::string>(), "modified");
  ASSERT_EQ(f.at("vertices_moved").size(), 1u);
  EXPECT_EQ(f.at("vertices_moved").at(0).at(0).get<double>(), 0);
  EXPECT_EQ(f.at("faces_added").size(), 0u);
}

// Issue 13: the same mesh in other bytes is reported for what it is, with exit 1.
TEST(DiffSameMesh, OrderAndFormattingAreReportedAsSuch) {
  CliHarness h;
  h.init();
  const std::string quad = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n";
  h.write("q.obj", quad);
  h.must({"add", "q.obj"});
  h.must({"commit", "-q", "-m", "quad"});
  struct Case {
    std::string bytes, says;
  };
  for (const Case& c : {Case{"v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nv 1 1 0\r\nf 1 2 3\r\nf 2 4 3\r\n", "formatting only"},
                        Case{"v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 2 4 3\nf 1 2 3\n", "face order changed"},
                        Case{"v 1 0 0\nv 0 0 0\nv 0 1 0\nv 1 1 0\nf 2 1 3\nf 1 4 3\n", "vertex order changed"}}) {
    SCOPED_TRACE(c.says);
    h.write("q.obj", c.bytes);
    CliResult r = h.run({"diff"});
    EXPECT_EQ(r.exit, kExitNo) << r.describe();
    EXPECT_TRUE(contains(r.out, "q.obj: " + c.says)) << r.out;
    Json j = Json::parse(h.run({"diff", "--json"}).out);
    EXPECT_EQ(j.at("files").at(0).at("same_mesh").get<std::string>(), c.says);
    EXPECT_TRUE(contains(h.must({"status"}).out, "q.obj (" + c.says + ")")) << h.run({"status"}).out;
    EXPECT_EQ(h.status_json().at("unstaged").at(0).at("same_mesh").get<std::string>(), c.says);
    h.write("other.obj", c.bytes);
    r = h.run({"diff", "--no-index", h.path("other.obj").string(), h.path("q.obj").string()});
    EXPECT_EQ(r.exit, kExitOk) << "the same bytes";
    h.write("other.obj", quad);
    r = h.run({"diff", "--no-index", h.path("other.obj").string(), h.path("q.obj").string()});
    EXPECT_EQ(r.exit, kExitNo) << r.describe();
    EXPECT_TRUE(contains(r.out, c.says)) << r.out;
    fs::remove(h.path("other.obj"));
    // Committed, the two versions differ the same way.
    h.must({"commit", "-q", "-a", "-m", c.says});
    r = h.run({"diff", "HEAD~1", "HEAD"});
    EXPECT_EQ(r.exit, kExitNo) << r.describe();
    EXPECT_TRUE(contains(r.out, "q.obj: " + c.says)) << r.out;
    h.write("q.obj", quad);
    h.must({"commit", "-q", "-a", "-m", "back"});
  }
  EXPECT_EQ(h.run({"diff", "HEAD~1", "HEAD~1"}).exit, kExitOk);
}

TEST_F(DiffRepoTest, ImageShowsBothSides) {
  fs::path png = h.io() / "diff.png";
  CliResult r = h.run({"diff", "--image", png.string(), "--size", "400x300", "--view", "front"});
  ASSERT_EQ(r.exit, kExitNo) << r.describe();
  core::render::Image img = core::render::read_png(png);
  EXPECT_EQ(img.width, 400);
  EXPECT_EQ(img.height, 300);
  // The moved vertex is full blue on both sides: some pixel in each half is bluish.
  bool left = false, right = false;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      auto c = img.at(x, y);
      if (hue_of(c, kTwoWayHues) == Hue::Moved) (x < img.width / 2 ? left : right) = true;
    }
  EXPECT_TRUE(left);
  EXPECT_TRUE(right);
  EXPECT_EQ(h.run({"diff", "--image", png.string(), "--size", "12"}).exit, kExitError);
  EXPECT_EQ(h.run({"diff", "--image", png.string(), "--view", "below"}).exit, kExitError);
  // A picture goes only where the directory exists; no directory is made for it.
  CliResult nodir = h.run({"diff", "--image", (h.io() / "no" / "diff.png").string()});
  EXPECT_EQ(nodir.exit, kExitError) << nodir.describe();
  EXPECT_TRUE(contains(nodir.err, "no directory")) << nodir.describe();
  EXPECT_FALSE(fs::exists(h.io() / "no"));
  // Replacing a picture leaves nothing beside it.
  EXPECT_EQ(h.run({"diff", "-q", "--image", png.string()}).exit, kExitNo);
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(h.io())) files += e.path().filename().string().find("diff.png") != std::string::npos;
  EXPECT_EQ(files, 1u);
}

// The 70k-face bunny with a stroke: the 30 vertices nearest vertex 1000 lifted by 0.3 of
// their spacing (`lift`); `far` is the vertex farthest from the stroke.
struct BunnyStroke {
  core::Mesh mesh;
  double lift = 0;
  uint32_t far = 0;
};
BunnyStroke bunny_stroke() {
  BunnyStroke b;
  core::Mesh& m = b.mesh;
  m = load_mesh("meshes/c3d_stanford-bunny.obj");
  const core::geometry::Vec3 c = core::geometry::position(m, 1000);
  std::vector<std::pair<double, uint32_t>> near;
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    near.push_back({core::geometry::distance2(core::geometry::position(m, v), c), v});
  std::partial_sort(near.begin(), near.begin() + 30, near.end());
  b.lift = core::geometry::distance(core::geometry::position(m, near[1].second), c) * 0.3;
  for (size_t k = 0; k < 30; ++k) m.positions[3 * near[k].second + 1] += b.lift;
  b.far = std::max_element(near.begin() + 30, near.end())->second;
  return b;
}

TEST(DiffImage, AStrokeOnADenseMeshGetsACloseUp) {
  // 30 vertices of the 70k-face bunny moved by a hair: a few pixels at the scale of the
  // whole mesh, so the picture adds a row that frames the spot.
  CliHarness h;
  core::Mesh m = bunny_stroke().mesh;
  fs::path a = shared_data("meshes/c3d_stanford-bunny.obj"), b = h.io() / "stroke.obj", png = h.io() / "stroke.png";
  write_whole_file(b, core::write_mesh(m));
  CliResult r = h.run({"diff", "--no-index", a.string(), b.string(), "--image", png.string(), "--size", "800x600"});
  ASSERT_EQ(r.exit, kExitNo) << r.describe();
  core::render::Image img = core::render::read_png(png);
  // Bluish pixels: a handful in the main row, hundreds in the close-up row below it.
  size_t top = 0, bottom = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      auto p = img.at(x, y);
      if (hue_of(p, kTwoWayHues) == Hue::Moved) ++(y < img.height * 3 / 5 ? top : bottom);
    }
  EXPECT_GT(bottom, 200u) << "top " << top;
  EXPECT_GT(bottom, top * 5) << "top " << top;
}

TEST(DiffImage, AStrokeBesideALargeMoveIsVividInItsCloseUp) {
  // One vertex pulled far out and, elsewhere, a stroke of 30 vertices moved a hundred
  // times less: in the whole picture the stroke is all but gray (blue is scaled to the
  // largest move), in its close-up it is scaled to its own largest move.
  CliHarness h;
  BunnyStroke stroke = bunny_stroke();
  core::Mesh& m = stroke.mesh;
  m.positions[3 * stroke.far + 2] += 100 * stroke.lift;
  fs::path a = shared_data("meshes/c3d_stanford-bunny.obj"), b = h.io() / "two.obj", png = h.io() / "two.png";
  write_whole_file(b, core::write_mesh(m));
  CliResult r = h.run({"diff", "--no-index", a.string(), b.string(), "--image", png.string(), "--size", "800x600"});
  ASSERT_EQ(r.exit, kExitNo) << r.describe();
  core::render::Image img = core::render::read_png(png);
  // The close-up rows (below the top two fifths) hold the stroke, many pixels of vivid
  // blue; scaled to the spike's move it would be the palest blue (the move floor), and
  // only the spike's thin line would be vivid.
  size_t vivid_below = 0;
  for (int y = img.height * 2 / 5; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) vivid_below += share_of(img.at(x, y), Hue::Moved) > 0.75;
  EXPECT_GT(vivid_below, 300u);
}

TEST(DiffImage, AnEditAllOverTheMeshGetsNoCloseUpAndItsUvFacesAreRinged) {
  // Boxship from step 200 to its last: changes all over the ship, front and back. A
  // close-up of them would frame the whole ship again, smaller, so the picture keeps one
  // row of meshes and the uv row, in which the two changed faces (a few pixels each) are
  // ringed in the attributes colour.
  CliHarness h;
  fs::path png = h.io() / "ship.png";
  CliResult r = h.run({"diff", "--no-index", test::boxship(200).string(), test::boxship(306).string(), "--image",
                       png.string(), "--size", "800x600"});
  ASSERT_EQ(r.exit, kExitNo) << r.describe();
  core::render::Image img = core::render::read_png(png);
  std::vector<int> rules;  // the rows below the first begin under a gray rule across the width
  for (int y = 0; y < img.height; ++y) {
    bool all = true;
    for (int x = 0; x < img.width && all; ++x) all = img.at(x, y) == core::render::kRuleGray;
    if (all && (rules.empty() || rules.back() != y - 1)) rules.push_back(y);
  }
  ASSERT_EQ(rules.size(), 1u) << "a close-up row besides the uv row";
  size_t rings = 0;
  for (int y = rules[0]; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) rings += hue_of(img.at(x, y), kTwoWayHues) == Hue::Attributes;
  EXPECT_GT(rings, 100u);
}

TEST_F(DiffRepoTest, GitExternalDriver) {
  h.remove(".mvcs");
  auto git = [&](const std::vector<std::string>& args, const CliOptions& o = {}) {
    std::vector<std::string> argv{"/usr/bin/git", "-c", "user.name=T", "-c", "user.email=t@example.com"};
    argv.insert(argv.end(), args.begin(), args.end());
    return h.run_program(argv, o);
  };
  ASSERT_EQ(git({"init", "-q"}).exit, 0);
  write_whole_file(h.path(".gitattributes"), "*.obj diff=mesh\n");
  std::string driver = std::string(MVCS_BINARY) + " diff --git-driver";
  ASSERT_EQ(git({"config", "diff.mesh.command", driver}).exit, 0);
  h.copy_shared("meshes/c3d_suzanne.obj", "head.obj");
  ASSERT_EQ(git({"add", "-A"}).exit, 0);
  ASSERT_EQ(git({"commit", "-q", "-m", "one"}).exit, 0);
  std::string text = read_whole_file(h.path("head.obj"));
  text += "f 1 2 3\n";
  write_whole_file(h.path("head.obj"), text);
  CliResult d = git({"diff"});
  EXPECT_EQ(d.exit, 0) << d.describe();
  EXPECT_TRUE(contains(d.out, "head.obj: +1 face, -0 faces")) << d.out;
  // GIT_EXTERNAL_DIFF too, where git's temporary files carry no useful extension.
  CliResult e = git({"diff", "HEAD"}, CliOptions{{{"GIT_EXTERNAL_DIFF", driver}}});
  EXPECT_EQ(e.exit, 0) << e.describe();
  EXPECT_TRUE(contains(e.out, "+1 face")) << e.out;
}

TEST(DiffErrors, BadInputIsAnErrorWithItsPlace) {
  CliHarness h;
  write_whole_file(h.path("bad.obj"), "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
  h.copy_shared("meshes/c3d_suzanne.obj", "good.obj");
  CliResult r = h.run({"diff", "--no-index", "good.obj", "bad.obj"});
  EXPECT_EQ(r.exit, kExitError);
  EXPECT_TRUE(contains(r.err, "bad.obj:3")) << r.err;
  EXPECT_EQ(h.run({"diff", "--no-index", "good.obj", "missing.obj"}).exit, kExitError);
  EXPECT_EQ(h.run({"diff", "--no-index", "good.obj"}).exit, kExitError);
  EXPECT_EQ(h.run({"diff", "--no-index", "good.obj", "good.obj"}).exit, kExitOk);
  h.init();
  h.must({"add", "good.obj"});
  h.must({"commit", "-q", "-m", "x"});
  EXPECT_EQ(h.run({"diff", "nosuchrev"}).exit, kExitError);
  EXPECT_EQ(h.run({"diff", "HEAD", "--", "nosuchpath"}).exit, kExitError);
  EXPECT_EQ(h.run({"fsck"}).exit, kExitOk);
}

}  // namespace
}  // namespace mvcs::test
