// End-to-end blame on boxship snapshots: the table, --json (face order, every face), and
// --image (a PNG whose colours are the legend's).
#include <gtest/gtest.h>

#include <set>

#include "core/render/Image.h"
#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

class BlameCli : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    for (int step : {20, 80, 140, 200, 306}) {
      h.copy_in(boxship(step), "ship.obj");
      h.must({"add", "ship.obj"});
      h.must({"commit", "-q", "-m", "step " + std::to_string(step)});
    }
    ids = h.commit_ids();
  }
  CliHarness h;
  std::vector<std::string> ids;
};

TEST_F(BlameCli, JsonListsEveryFaceInOrderWithItsCommit) {
  Json j = h.json_of({"blame", "--json", "ship.obj"});
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(keys_of(j), std::vector<std::string>{"faces"});
  const Json& faces = j.at("faces");
  CliResult count = h.run_program({python3(), "-c",
                                   "import sys\nprint(sum(1 for l in open(sys.argv[1]) if l.startswith('f ')))",
                                   h.path("ship.obj").string()});
  ASSERT_EQ(faces.size(), size_t(std::stoul(count.out)));
  std::set<std::string> owners;
  for (size_t i = 0; i < faces.size(); ++i) {
    EXPECT_EQ(keys_of(faces.at(i)), (std::vector<std::string>{"face", "commit"}));
    ASSERT_EQ(size_t(faces.at(i).at("face").get<double>()), i);
    std::string c = faces.at(i).at("commit").get<std::string>();
    ASSERT_TRUE(std::find(ids.begin(), ids.end(), c) != ids.end()) << c;
    owners.insert(c);
  }
  EXPECT_GT(owners.size(), 1u);
  // An older revision: only its own ancestors own faces.
  Json old = h.json_of({"blame", "--json", "ship.obj", "HEAD~3"});
  for (const auto& f : old.at("faces")) {
    std::string c = f.at("commit").get<std::string>();
    EXPECT_TRUE(c == ids[3] || c == ids[4]) << c;
  }
}

TEST_F(BlameCli, TableGroupsFacesByCommit) {
  CliResult r = h.must({"blame", "ship.obj"});
  auto lines = split_lines(r.out);
  ASSERT_GE(lines.size(), 2u) << r.out;
  EXPECT_TRUE(contains(lines[0], "ship.obj at " + ids[0].substr(0, 7))) << lines[0];
  EXPECT_TRUE(contains(lines[0], "(5 commits changed it)")) << lines[0];
  Json j = h.json_of({"blame", "--json", "ship.obj"});
  std::map<std::string, size_t> per_commit;
  for (const auto& f : j.at("faces")) ++per_commit[f.at("commit").get<std::string>()];
  ASSERT_EQ(lines.size(), per_commit.size() + 1) << r.out;
  for (size_t i = 1; i < lines.size(); ++i) {
    std::string shortid = lines[i].substr(0, 7);
    std::string full;
    for (const auto& [id, n] : per_commit)
      if (id.compare(0, 7, shortid) == 0) full = id;
    ASSERT_FALSE(full.empty()) << lines[i];
    EXPECT_TRUE(contains(lines[i], std::to_string(per_commit[full]) + " faces")) << lines[i];
    EXPECT_TRUE(contains(lines[i], kAuthorName)) << lines[i];
    EXPECT_TRUE(contains(lines[i], "step ")) << lines[i];
    EXPECT_TRUE(contains(lines[i], "]..[")) << lines[i];
  }
}

TEST_F(BlameCli, ImageColoursFacesByAgeWithALegend) {
  CliResult r = h.must({"blame", "ship.obj", "--image", "../io/blame.png", "--size", "480x360", "--view", "front"});
  EXPECT_TRUE(contains(r.out, "wrote ../io/blame.png")) << r.out;
  core::render::Image img = core::render::read_png(h.io() / "blame.png");
  EXPECT_EQ(img.width, 480);
  EXPECT_EQ(img.height, 360);
  // Several distinct saturated colours (the ramp), not one gray mesh.
  std::set<uint32_t> colours;
  for (int y = 0; y < img.height; y += 2)
    for (int x = 0; x < img.width; x += 2) {
      auto c = img.at(x, y);
      int mx = std::max({c.r, c.g, c.b}), mn = std::min({c.r, c.g, c.b});
      if (mx - mn > 60) colours.insert((uint32_t(c.r) / 32) << 16 | (uint32_t(c.g) / 32) << 8 | (uint32_t(c.b) / 32));
    }
  EXPECT_GE(colours.size(), 3u);
  EXPECT_EQ(h.run({"blame", "ship.obj", "--image", "x.png", "--size", "0x5"}).exit, kExitError);
  EXPECT_EQ(h.run({"blame", "ship.obj", "--image", "x.png", "--view", "up"}).exit, kExitError);
  EXPECT_FALSE(h.exists("x.png"));
}

TEST_F(BlameCli, FollowsRenamesAndReportsErrorsClearly) {
  std::string before = h.must({"blame", "--json", "ship.obj"}).out;
  h.must({"mv", "ship.obj", "boat.obj"});
  h.must({"commit", "-q", "-m", "rename"});
  // The rename changed no face: every face keeps its commit.
  EXPECT_EQ(h.must({"blame", "--json", "boat.obj"}).out, before);
  // Renamed and edited in one go (rm + add): faces carried over keep their commits too.
  h.must({"rm", "-q", "boat.obj"});
  h.copy_in(boxship(300), "hull.obj");
  h.must({"add", "hull.obj"});
  h.must({"commit", "-q", "-m", "hull"});
  Json hull = h.json_of({"blame", "--json", "hull.obj"});
  std::set<std::string> owners;
  for (const auto& f : hull.at("faces")) owners.insert(f.at("commit").get<std::string>());
  EXPECT_GT(owners.size(), 1u);
  EXPECT_TRUE(owners.count(ids[1]) || owners.count(ids[2])) << "older commits still own faces";
  // Errors are clear.
  CliResult bad = h.run({"blame", "nope.obj"});
  EXPECT_EQ(bad.exit, kExitError);
  EXPECT_TRUE(contains(bad.err, "nope.obj")) << bad.err;
  bad = h.run({"blame", "ship.obj", "nosuchrev"});
  EXPECT_EQ(bad.exit, kExitError);
  EXPECT_EQ(h.must({"blame", "--help"}).exit, 0);
}

}  // namespace
}  // namespace mvcs::test
