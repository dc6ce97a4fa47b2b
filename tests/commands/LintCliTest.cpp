// `mvcs lint` end to end: the faces halfedge-based tools reject (a bowtie vertex, an
// inconsistently wound pair) reported with their indices as warnings, --strict turning
// warnings into exit 1, and --json listing every finding.
#include <gtest/gtest.h>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

// A fan closed around vertex 0 and a triangle touching only that vertex (face 4).
constexpr const char* kBowtie =
    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv -1 0 0\nv 0 -1 0\nv 0 0 1\nv 0 1 1\n"
    "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 2\nf 1 6 7\n";
// Faces 0 and 1 both run along edge 1 -> 2.
constexpr const char* kWoundPair = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 3 4\n";

class LintCli : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    h.write("bowtie.obj", kBowtie);
    h.write("wound.obj", kWoundPair);
    h.copy_shared("meshes/igl_cube.off", "cube.off");
    h.must({"add", "bowtie.obj", "wound.obj", "cube.off"});
  }
  CliHarness h;
};

TEST_F(LintCli, ReportsHalfedgeRejectionsAsWarningsWithIndices) {
  CliResult r = h.run({"lint"});
  EXPECT_EQ(r.exit, kExitOk) << r.describe();
  EXPECT_TRUE(contains(r.out, "bowtie.obj: warning: 1 faces that halfedge-based tools will reject or split "
                              "(e.g. face 4: bowtie vertex 0)")) << r.out;
  EXPECT_TRUE(contains(r.out, "wound.obj: warning: 1 faces that halfedge-based tools will reject or split "
                              "(e.g. face 1: wound against face 0 on edge 1-2)")) << r.out;
  EXPECT_TRUE(contains(r.out, "cube.off: ok (6 faces, 8 vertices)")) << r.out;
  EXPECT_EQ(r.err, "");

  CliResult strict = h.run({"lint", "--strict", "wound.obj"});
  EXPECT_EQ(strict.exit, kExitNo) << strict.describe();
  EXPECT_EQ(h.run({"lint", "--strict", "cube.off"}).exit, kExitOk);
  // The sample hook lints with no --strict: warnings never refuse a commit.
  EXPECT_EQ(h.run({"lint", "--cached"}).exit, kExitOk);
}

TEST_F(LintCli, JsonListsEveryFinding) {
  // A NaN vertex (an error), an unreferenced vertex, a degenerate face and a third face
  // on edge 0-1, besides the bowtie and the wound pair.
  h.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv 0 -1 0\nv 0 0 1\nv 5 5 5\n"
                     "f 1 2 3\nf 2 1 5\nf 1 2 6\nf 1 1 2\nf 4 3 2\n");
  CliResult r = h.run({"lint", "--json", "bad.obj", "bowtie.obj", "wound.obj", "cube.off"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();  // the NaN
  Json j = Json::parse(r.out);
  ASSERT_EQ(j.at("files").size(), 4u) << r.out;
  std::map<std::string, Json> by_path;
  for (const Json& f : j.at("files")) by_path[f.at("path").get<std::string>()] = f;

  auto finding = [&](const std::string& path, const std::string& check) {
    for (const Json& f : by_path.at(path).at("findings"))
      if (f.at("check") == check) return f;
    ADD_FAILURE() << path << " has no " << check << ":\n" << r.out;
    return Json();
  };
  const Json& bad = by_path.at("bad.obj");
  EXPECT_EQ(bad.at("faces"), 5);
  EXPECT_EQ(bad.at("vertices"), 7);
  EXPECT_EQ(finding("bad.obj", "nan_vertices"),
            Json::parse(R"({"check":"nan_vertices","severity":"error","count":1,"vertices":[3]})"));
  EXPECT_EQ(finding("bad.obj", "unreferenced_vertices"),
            Json::parse(R"({"check":"unreferenced_vertices","severity":"warning","count":1,"vertices":[6]})"));
  EXPECT_EQ(finding("bad.obj", "degenerate_faces"),
            Json::parse(R"({"check":"degenerate_faces","severity":"warning","count":2,"faces":[3,4]})"));
  EXPECT_EQ(finding("bad.obj", "nonmanifold_edges"),
            Json::parse(R"({"check":"nonmanifold_edges","severity":"warning","count":1,"edges":[[0,1]]})"));
  EXPECT_EQ(finding("bad.obj", "halfedge_rejected_faces"),
            Json::parse(R"({"check":"halfedge_rejected_faces","severity":"warning","count":2,"faces":[
              {"face":2,"reason":"nonmanifold_edge","edge":[0,1],"neighbour":0},
              {"face":3,"reason":"repeated_vertex","vertex":0}]})"));
  EXPECT_EQ(finding("bowtie.obj", "halfedge_rejected_faces").at("faces"),
            Json::parse(R"([{"face":4,"reason":"bowtie_vertex","vertex":0}])"));
  EXPECT_EQ(finding("wound.obj", "halfedge_rejected_faces").at("faces"),
            Json::parse(R"([{"face":1,"reason":"inconsistent_winding","edge":[1,2],"neighbour":0}])"));
  EXPECT_EQ(by_path.at("cube.off").at("findings"), Json::array());

  // Every offender, not only the first five the text form shows.
  std::string many = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  for (int i = 0; i < 8; ++i) many += "v 9 9 " + std::to_string(i) + "\n";
  many += "f 1 2 3\n";
  h.write("many.obj", many);
  Json m = Json::parse(h.must({"lint", "--json", "many.obj"}).out);
  EXPECT_EQ(m.at("files").at(0).at("findings").at(0).at("vertices"), Json::parse("[3,4,5,6,7,8,9,10]"));
  EXPECT_TRUE(contains(h.must({"lint", "many.obj"}).out, "8 unreferenced vertices (e.g. vertex 3, vertex 4, "
                                                          "vertex 5, vertex 6, vertex 7, ...)"));
  // An unreadable mesh is an error finding of its own.
  h.write("broken.obj", "v 0 0 0\nf 1 2 3\n");
  CliResult b = h.run({"lint", "--json", "broken.obj"});
  EXPECT_EQ(b.exit, kExitNo) << b.describe();
  Json bj = Json::parse(b.out).at("files").at(0);
  EXPECT_EQ(bj.at("path"), "broken.obj");
  EXPECT_TRUE(contains(bj.at("unreadable").get<std::string>(), "broken.obj:2")) << b.out;
}

}  // namespace
}  // namespace mvcs::test
