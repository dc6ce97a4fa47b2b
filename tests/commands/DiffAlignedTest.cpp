// Issue 15 end to end: diffs and merges of meshes turned, rescaled, mirrored, moved part
// by part, bent, posed and heavily sculpted, scored against bench/edit_pair_transform.py's
// known answers.
#include <gtest/gtest.h>

#include <cstring>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

fs::path transform_generator() { return fs::path(MVCS_SOURCE_DIR) / "bench" / "edit_pair_transform.py"; }

struct Case {
  Json score, diff;
  std::string line;
  fs::path dir;
};

Case run_case(CliHarness& h, const std::string& mesh, const std::string& kind, int seed,
              const std::vector<std::string>& extra = {}) {
  Case c;
  c.dir = h.io() / (mesh + "-" + kind + "-" + std::to_string(seed));
  CliResult gen = h.run_program({python3(), transform_generator().string(), shared_data("meshes/" + mesh).string(),
                                 c.dir.string(), kind, std::to_string(seed), "--shared", shared_dir().string()});
  EXPECT_EQ(gen.exit, 0) << gen.describe();
  std::vector<std::string> args{"diff", "--no-index", "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back((c.dir / "a.obj").string());
  args.push_back((c.dir / "b.obj").string());
  CliResult d = h.run(args);
  EXPECT_EQ(d.exit, kExitNo) << d.describe();
  write_whole_file(c.dir / "diff.json", d.out);
  c.diff = Json::parse(d.out);
  args.erase(std::find(args.begin(), args.end(), "--json"));
  c.line = h.run(args).out;
  CliResult s = h.run_program({python3(), shared_tool("score_diff.py").string(), (c.dir / "diff.json").string(),
                               (c.dir / "truth.json").string()});
  EXPECT_EQ(s.exit, 0) << s.describe();
  c.score = Json::parse(s.out);
  return c;
}

TEST(DiffAligned, WholeMeshSimilaritiesAreStatedOnceAndChangeNoFace) {
  CliHarness h;
  for (const std::string mesh : {"c3d_spot.obj", "c3d_fandisk.obj", "igl_cube_40k.obj"})
    for (const std::string kind : {"units", "axis-swap", "axis-reflect", "rotate-scale"})
      for (int seed : {1, 2}) {
        SCOPED_TRACE(mesh + " " + kind + " " + std::to_string(seed));
        Case c = run_case(h, mesh, kind, seed);
        EXPECT_EQ(c.diff.at("faces_added").size(), 0u);
        EXPECT_EQ(c.diff.at("faces_deleted").size(), 0u);
        EXPECT_EQ(c.diff.at("vertices_moved").size(), 0u) << "round-off of the aligned position is no move";
        const Json& t = c.diff.at("transform");
        ASSERT_TRUE(t.is_object());
        EXPECT_TRUE(t.at("whole").get<bool>());
        EXPECT_EQ(t.at("matrix").size(), 16u);
        EXPECT_TRUE(contains(c.line, "b.obj: whole mesh ")) << c.line;
        EXPECT_TRUE(contains(c.line, "; otherwise unchanged")) << c.line;
        if (mesh != "igl_cube_40k.obj") EXPECT_GE(c.score.at("vertex_acc").get<double>(), 0.99);
      }
}

TEST(DiffAligned, EditsPartsAndDeformationsMeetTheTargets) {
  CliHarness h;
  struct Kind {
    std::string mesh, kind;
  };
  for (const Kind& k : std::vector<Kind>{{"c3d_spot.obj", "similarity+edit"}, {"c3d_fandisk.obj", "similarity+edit"},
                                         {"c3d_beetle.obj", "part-rigid"}, {"c3d_spot.obj", "bend"},
                                         {"c3d_fandisk.obj", "twist"}, {"c3d_spot.obj", "inflate"},
                                         {"c3d_fandisk.obj", "pose"}, {"c3d_spot.obj", "heavy-sculpt"},
                                         {"c3d_fandisk.obj", "heavy-sculpt"},
                                         // The lid's knob is four identical patches that all
                                         // moved: taken in part order, the first took the
                                         // image the last one moved least under (0.879).
                                         {"c3d_teapot.obj", "heavy-sculpt"}}) {
    SCOPED_TRACE(k.mesh + " " + k.kind);
    Case c = run_case(h, k.mesh, k.kind, 1);
    EXPECT_GE(c.score.at("vertex_acc").get<double>(), 0.99);
    EXPECT_LE(c.score.at("spurious").get<double>(), 0.01);
    if (k.kind == "similarity+edit") {
      EXPECT_TRUE(contains(c.line, "b.obj: whole mesh turned ")) << c.line;
      EXPECT_TRUE(contains(c.line, "; then +")) << c.line;
    }
    if (k.kind == "part-rigid") EXPECT_FALSE(c.diff.at("transform").at("whole").get<bool>());
  }
}

TEST(DiffAligned, NoAlignMatchesInTheFilesOwnFrames) {
  CliHarness h;
  Case c = run_case(h, "c3d_spot.obj", "axis-swap", 1, {"--no-align"});
  EXPECT_TRUE(c.diff.at("transform").is_null());
  // The connectivity still matches every face (topology seeds), but every vertex moved.
  EXPECT_EQ(c.diff.at("vertices_moved").size(), c.diff.at("a").at("vertices").get<size_t>());
  EXPECT_GE(c.score.at("vertex_acc").get<double>(), 0.99);
}

// Y-up to Z-up: x y z -> x -z y for positions and normals, 17 digits.
std::string turned_obj(const std::string& text) {
  std::string out;
  size_t at = 0;
  while (at < text.size()) {
    size_t end = text.find('\n', at);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(at, end - at);
    for (const char* tag : {"v ", "vn "})
      if (line.rfind(tag, 0) == 0) {
        double x, y, z;
        std::sscanf(line.c_str() + std::strlen(tag), "%lf %lf %lf", &x, &y, &z);
        char buf[128];
        std::snprintf(buf, sizeof buf, "%s%.17g %.17g %.17g", tag, x, -z, y);
        line = buf;
      }
    out += line + "\n";
    at = end + 1;
  }
  return out;
}

TEST(DiffAligned, RepositoryDiffAndMergeAcrossAReorientation) {
  CliHarness h;
  h.init();
  h.copy_shared("meshes/c3d_suzanne.obj", "head.obj");
  h.must({"add", "head.obj"});
  h.must({"commit", "-q", "-m", "first"});
  const std::string base = read_whole_file(h.path("head.obj"));
  h.must({"branch", "z-up"});
  // Ours: one vertex pulled (the first `v` line's x).
  std::string edited = base;
  auto v = edited.find("\nv ") + 3;
  edited.replace(v, edited.find(' ', v) - v, "1.5");
  h.write("head.obj", edited);
  h.must({"commit", "-q", "-a", "-m", "pull the first vertex"});
  h.must({"switch", "-q", "z-up"});
  h.write("head.obj", turned_obj(base));
  h.must({"commit", "-q", "-a", "-m", "Y-up to Z-up"});
  CliResult d = h.run({"diff", "HEAD~1", "HEAD"});
  EXPECT_EQ(d.exit, kExitNo);
  EXPECT_TRUE(contains(d.out, "head.obj: whole mesh turned 90\u00b0 about x; otherwise unchanged")) << d.out;

  h.must({"switch", "-q", "main"});
  CliResult m = h.run({"merge", "z-up", "-m", "merge z-up"});
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  EXPECT_TRUE(contains(m.out, "theirs turned 90\u00b0 about x as a whole")) << m.out;
  // The result is ours' edit under theirs' turn: the turned edit, vertex for vertex.
  write_whole_file(h.io() / "want.obj", turned_obj(edited));
  CliResult same = h.mesh_equal(h.path("head.obj"), h.io() / "want.obj");
  EXPECT_EQ(same.exit, 0) << same.describe();
  EXPECT_EQ(h.run({"fsck"}).exit, kExitOk);
}

}  // namespace
}  // namespace mvcs::test
