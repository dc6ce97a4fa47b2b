// End to end: import-sequence, summarize (3DFlow and MeshFlow), log --summarize and
// --touching, --images, on the shared recorded sessions.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "core/render/Image.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

void import(CliHarness& h, const std::string& session) {
  h.init();
  h.must({"import-sequence", shared_data("workflows/" + session).string()});
}

TEST(SummarizeCli, JsonSchemaLevelsPartitionAndPassCheckSummary) {
  CliHarness h;
  import(h, "scout-task/artist0");
  CliResult r = h.must({"summarize", "artist0.obj", "--steps", "5,10,100000", "--json"});
  Json j = Json::parse(r.out);
  EXPECT_EQ(j.at("path").get<std::string>(), "artist0.obj");
  size_t n = j.at("commits").size();
  ASSERT_GT(n, 100u);
  EXPECT_EQ(j.at("commits").at(0).get<std::string>().size(), 64u);
  ASSERT_EQ(j.at("levels").size(), 3u);
  std::vector<size_t> want{5, 10, n};  // in the order asked, clamped
  for (size_t l = 0; l < 3; ++l) {
    const Json& level = j.at("levels").at(l);
    EXPECT_EQ(size_t(level.at("n").get<double>()), want[l]);
    ASSERT_EQ(level.at("steps").size(), want[l]);
    std::vector<size_t> all;
    for (const Json& s : level.at("steps")) {
      EXPECT_EQ(keys_of(s), (std::vector<std::string>{"commits", "faces_added", "faces_deleted", "area_added",
                                                    "area_deleted", "bbox"}));
      for (const Json& c : s.at("commits")) all.push_back(size_t(c.get<double>()));
      if (!s.at("bbox").is_null()) EXPECT_EQ(s.at("bbox").size(), 2u);
    }
    std::sort(all.begin(), all.end());
    for (size_t i = 0; i < all.size(); ++i) ASSERT_EQ(all[i], i) << "level " << want[l] << " is no partition";
    EXPECT_EQ(all.size(), n);
  }
  write_whole_file(h.io() / "summary.json", r.out);
  CliResult check = h.run_program({python3(), shared_tool("check_summary.py").string(),
                                   shared_data("workflows/scout-task/artist0").string(),
                                   (h.io() / "summary.json").string()});
  ASSERT_EQ(check.exit, 0) << check.describe();
  Json c = Json::parse(check.out);
  EXPECT_EQ(size_t(c.at("commits").get<double>()), n);
  for (size_t l = 0; l < 2; ++l) {
    EXPECT_TRUE(c.at("levels").at(l).at("partition").get<bool>());
    EXPECT_TRUE(c.at("levels").at(l).at("dependencies_kept").get<bool>());
    EXPECT_LT(c.at("levels").at(l).at("extent_vs_uniform").get<double>(), 1.0) << "3DFlow is not tighter than uniform intervals";
  }
}

TEST(SummarizeCli, LogSummarizeShowsStepsWithCommitsAndChanges) {
  CliHarness h;
  import(h, "scout-task/artist3");
  CliResult r = h.must({"log", "--summarize=4", "--", "artist3.obj"});
  EXPECT_NE(r.out.find("in 4 steps"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("step 4/4"), std::string::npos);
  EXPECT_NE(r.out.find("primitive_cube_add (topo_c)"), std::string::npos);
  EXPECT_NE(r.out.find(" faces  -"), std::string::npos);
  EXPECT_NE(r.out.find("region ("), std::string::npos);
  auto ids = h.commit_ids();
  EXPECT_NE(r.out.find(ids.back().substr(0, 10)), std::string::npos) << "the first commit is not listed";
  // The default, and the path left out when there is one mesh.
  EXPECT_NE(h.must({"log", "--summarize"}).out.find("in 8 steps"), std::string::npos);
  EXPECT_EQ(h.run({"log", "--summarize=0"}).exit, kExitError);
}

TEST(SummarizeCli, TouchingKeepsOnlyCommitsNearThePoint) {
  CliHarness h;
  import(h, "scout-task/artist1");
  auto all = split_lines(h.must({"log", "--oneline", "--", "artist1.obj"}).out);
  auto near = split_lines(h.must({"log", "--oneline", "--touching", "1,1,1:0.2", "--", "artist1.obj"}).out);
  auto none = split_lines(h.must({"log", "--touching", "100,100,100:1"}).out);
  EXPECT_GT(near.size(), 0u);
  EXPECT_LT(near.size(), all.size());
  EXPECT_TRUE(none.empty());
  EXPECT_EQ(h.run({"log", "--touching", "1,1"}).exit, kExitError);
  auto steps = h.must({"log", "--summarize=10", "--touching", "1,1,1:0.2"}).out;
  EXPECT_NE(steps.find("step 1/"), std::string::npos);
}

TEST(SummarizeCli, MeshflowCountsNeverRise) {
  CliHarness h;
  import(h, "scout-task/artist2");
  Json j = Json::parse(h.must({"summarize", "artist2.obj", "--meshflow", "--json"}).out);
  ASSERT_EQ(j.at("levels").size(), 11u);
  for (size_t l = 0; l < 11; ++l) EXPECT_EQ(size_t(j.at("levels").at(l).at("level").get<double>()), l);
  for (size_t l = 1; l < 11; ++l) EXPECT_LE(j.at("levels").at(l).at("clusters").get<double>(), j.at("levels").at(l - 1).at("clusters").get<double>());
  EXPECT_EQ(j.at("levels").at(0).at("clusters").get<double>(), 601);
  EXPECT_EQ(j.at("clusters").size(), size_t(j.at("levels").at(10).at("clusters").get<double>()));
  Json l5 = Json::parse(h.must({"summarize", "artist2.obj", "--meshflow", "--level", "5", "--json"}).out);
  EXPECT_EQ(l5.at("clusters").size(), size_t(j.at("levels").at(5).at("clusters").get<double>()));
  size_t tags = 0;
  for (const Json& c : l5.at("clusters")) tags += c.at("tags").size();
  EXPECT_EQ(double(tags), j.at("levels").at(1).at("clusters").get<double>()) << "level 5 does not cover the kept operations";
  EXPECT_EQ(h.run({"summarize", "artist2.obj", "--meshflow", "--level", "11"}).exit, kExitError);
}

TEST(SummarizeCli, ImagesAreWrittenPerStepWithAContactSheet) {
  CliHarness h;
  import(h, "scout-task/artist4");
  fs::path dir = h.io() / "shots";
  h.must({"summarize", "artist4.obj", "--steps", "3", "--images", dir.string()});
  for (const char* f : {"step_01.png", "step_02.png", "step_03.png", "summary.png"}) {
    ASSERT_TRUE(fs::exists(dir / f)) << f;
    auto img = core::render::read_png(dir / f);
    EXPECT_GT(img.width, 100);
    size_t green = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) {
        auto p = img.at(x, y);
        green += p.g > p.r + 40 && p.g > p.b + 40;
      }
    EXPECT_GT(green, 100u) << f << " shows no added (green) faces";
  }
}

TEST(SummarizeCli, ImportSequenceRefusesBadInputAndLeavesTheRepositoryAlone) {
  CliHarness h;
  h.init();
  h.copy_shared("workflows/boxship/0000.obj", "../io/s/0000.obj");
  write_whole_file(h.io() / "s/steps.jsonl",
                   "{\"op\":\"primitive_cube_add\",\"tag\":\"topo_c\",\"snapshot\":\"0000.obj\",\"camera\":[0,0,1],\"selection\":[]}\n"
                   "{\"op\":\"extrude\",\"tag\":\"topo_a\",\"snapshot\":\"0000.obj\",\"camera\":[0,0,1]\n");
  CliResult r = h.run({"import-sequence", (h.io() / "s").string()});
  EXPECT_EQ(r.exit, kExitError);
  EXPECT_NE(r.err.find("steps.jsonl:2"), std::string::npos) << r.err;
  EXPECT_NE(h.run({"log"}).exit, kExitOk) << "a commit was made";
  EXPECT_FALSE(h.exists("s.obj"));
  h.must({"fsck"});
  // Twice: the second refuses, nothing changes.
  h.must({"import-sequence", shared_data("workflows/scout-task/artist0").string()});
  auto before = h.commit_ids();
  EXPECT_EQ(h.run({"import-sequence", shared_data("workflows/scout-task/artist0").string()}).exit, kExitError);
  EXPECT_EQ(h.commit_ids(), before);
  EXPECT_TRUE(h.status_clean());
}

// A session imported within the racy window of its last file (a small one, as the
// Blender add-on records) leaves a clean status: the index knows the file's bytes.
TEST(SummarizeCli, ImportSequenceLeavesACleanStatusRightAway) {
  CliHarness h;
  h.init();
  write_whole_file(h.io() / "s/0000.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  write_whole_file(h.io() / "s/0001.obj", "v 0 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\n");
  write_whole_file(h.io() / "s/0002.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  std::string steps;
  for (int i = 0; i < 3; ++i)
    steps += "{\"op\":\"move\",\"tag\":\"trans\",\"snapshot\":\"000" + std::to_string(i) +
             ".obj\",\"camera\":[0,0,1],\"selection\":[]}\n";
  write_whole_file(h.io() / "s/steps.jsonl", steps);
  h.must({"import-sequence", "--path", "ship.obj", (h.io() / "s").string()});
  std::string why;
  EXPECT_TRUE(h.status_clean(&why)) << why;
  EXPECT_EQ(h.must({"status", "-s"}).out, "");
}

}  // namespace
}  // namespace mvcs::test
