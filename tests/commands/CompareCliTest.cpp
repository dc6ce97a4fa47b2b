// End to end: import-sequence --branch and compare on the shared scout task (five
// artists, artist0 the author).
#include <gtest/gtest.h>

#include <memory>

#include "core/render/Image.h"
#include "core/render/Palette.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

const std::vector<std::string> kArtists{"artist0", "artist1", "artist2", "artist3", "artist4"};

class CompareCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    h_ = std::make_unique<CliHarness>();
    h_->init();
    for (const auto& a : kArtists)
      h_->must({"import-sequence", shared_data("workflows/scout-task/" + a).string(), "--path", "ship.obj",
                "--branch", a});
    json_ = std::make_unique<Json>(Json::parse(h_->must(args({"--json"})).out));
  }
  static void TearDownTestSuite() {
    json_.reset();
    h_.reset();
  }
  static std::vector<std::string> args(std::vector<std::string> extra) {
    std::vector<std::string> a{"compare"};
    a.insert(a.end(), kArtists.begin(), kArtists.end());
    a.push_back("--path");
    a.push_back("ship.obj");
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
  static std::unique_ptr<CliHarness> h_;
  static std::unique_ptr<Json> json_;
};
std::unique_ptr<CliHarness> CompareCli::h_;
std::unique_ptr<Json> CompareCli::json_;

TEST_F(CompareCli, ImportToBranchesLeavesHeadAndTheWorkTreeAlone) {
  EXPECT_FALSE(fs::exists(h_->path("ship.obj")));
  EXPECT_TRUE(contains(h_->must({"status"}).out, "No commits yet"));
  CliResult again = h_->run({"import-sequence", shared_data("workflows/scout-task/artist1").string(), "--path",
                             "ship.obj", "--branch", "artist1"});
  EXPECT_EQ(again.exit, kExitError) << again.describe();
  EXPECT_TRUE(contains(again.err, "already exists")) << again.err;
}

TEST_F(CompareCli, JsonHasTheDocumentedKeysAndASymmetricMatrix) {
  const Json& j = *json_;
  EXPECT_EQ(keys_of(j), (std::vector<std::string>{"workflows", "labels", "distance"}));
  ASSERT_EQ(j.at("workflows").size(), 5u);
  size_t n = 0;
  for (size_t w = 0; w < 5; ++w) {
    const Json& wf = j.at("workflows").at(w);
    EXPECT_EQ(keys_of(wf), (std::vector<std::string>{"ref", "commits"}));
    EXPECT_EQ(wf.at("ref").get<std::string>(), kArtists[w]);
    // Every commit of the branch: each branch is a root commit of its own.
    std::string log = h_->must({"log", "--oneline", kArtists[w]}).out;
    EXPECT_EQ(wf.at("commits").size(), split_lines(log).size());
    EXPECT_EQ(wf.at("commits").at(0).get<std::string>().size(), 64u);
    n += wf.at("commits").size();
  }
  EXPECT_EQ(keys_of(j.at("labels")), (std::vector<std::string>{"global", "local"}));
  EXPECT_GT(j.at("labels").at("global").get<double>(), 0);
  const Json& d = j.at("distance");
  ASSERT_EQ(d.size(), n);
  for (size_t i = 0; i < n; ++i) {
    ASSERT_EQ(d.at(i).size(), n);
    EXPECT_EQ(d.at(i).at(i).get<double>(), 0);
    for (size_t k = 0; k < i; ++k) ASSERT_EQ(d.at(i).at(k).get<double>(), d.at(k).at(i).get<double>());
  }
  // The shared starting cube: the first snapshot of every workflow, at distance 0.
  size_t row = 0;
  for (size_t w = 0; w < 5; ++w) {
    EXPECT_EQ(d.at(0).at(row).get<double>(), 0) << kArtists[w];
    row += j.at("workflows").at(w).at("commits").size();
  }
}

TEST_F(CompareCli, ASecondCompareReadsTheCacheAndGivesTheSameResult) {
  CliResult r = h_->must(args({"--json"}));
  EXPECT_EQ(Json::parse(r.out), *json_);
  EXPECT_TRUE(contains(h_->must(args({})).out, "(cached)"));
  CliResult fresh = h_->must(args({"--json", "--no-cache"}));
  EXPECT_EQ(Json::parse(fresh.out), *json_);
  EXPECT_TRUE(h_->must({"fsck"}).ok());
}

TEST_F(CompareCli, AnotherComparisonReusesTheMatchingsItShares) {
  // artist0 and artist2 were matched in the fixture's comparison of all five: their
  // steps, artist2's final and its matches along the way are kept in the repository.
  std::vector<std::string> three{"compare", "artist0", "artist2", "artist4", "--path", "ship.obj"};
  CliResult first = h_->must(three);
  EXPECT_TRUE(contains(split_lines(first.out).at(0), " matchings from earlier comparisons")) << first.out;
  EXPECT_FALSE(contains(first.out, "(cached)")) << first.out;
  auto json = three;
  json.push_back("--json");
  Json cached = Json::parse(h_->must(json).out);
  json.push_back("--no-cache");
  EXPECT_EQ(cached, Json::parse(h_->must(json).out));
  EXPECT_TRUE(h_->must({"fsck"}).ok());
}

TEST_F(CompareCli, ClosestRunsForwardWithTheAuthorsTimeline) {
  const Json& j = *json_;
  const Json& d = j.at("distance");
  std::vector<size_t> first{0};
  for (const Json& wf : j.at("workflows")) first.push_back(first.back() + wf.at("commits").size());
  std::vector<size_t> last(5, 0);
  std::vector<size_t> along;  // the author's snapshots every 20, and the final
  for (size_t n = 0; n + 1 < first[1]; n += 20) along.push_back(n);
  along.push_back(first[1] - 1);
  for (size_t n : along) {
    Json c = Json::parse(h_->must(args({"--closest", "artist0:" + std::to_string(n), "--json"})).out);
    EXPECT_EQ(keys_of(c), (std::vector<std::string>{"closest"}));
    ASSERT_EQ(c.at("closest").size(), 4u);
    for (size_t k = 0; k < 4; ++k) {
      const Json& e = c.at("closest").at(k);
      EXPECT_EQ(keys_of(e), (std::vector<std::string>{"ref", "index", "commit", "distance"}));
      size_t w = k + 1, i = size_t(e.at("index").get<double>());
      EXPECT_EQ(e.at("ref").get<std::string>(), kArtists[w]);
      EXPECT_EQ(e.at("commit"), j.at("workflows").at(w).at("commits").at(i));
      EXPECT_EQ(e.at("distance").get<double>(), d.at(n).at(first[w] + i).get<double>());
      if (n == 0) EXPECT_EQ(i, 0u) << "the shared cube";
      EXPECT_GE(i, last[w]) << kArtists[w] << " ran back at the author's " << n;
      last[w] = i;
    }
  }
  std::string text = h_->must(args({"--closest", "artist2:5"})).out;
  EXPECT_TRUE(contains(text, "closest to artist2:5")) << text;
  EXPECT_EQ(h_->run(args({"--closest", "artist2:100000"})).exit, kExitError);
  EXPECT_EQ(h_->run(args({"--closest", "nobody:1"})).exit, kExitError);
}

TEST_F(CompareCli, TheReportHasEveryWorkflowItsSpikesAndTheFinals) {
  std::string out = h_->must(args({})).out;
  EXPECT_TRUE(contains(out, "artist0 (reference): ")) << out;
  for (size_t w = 1; w < 5; ++w) EXPECT_TRUE(contains(out, kArtists[w] + ": ")) << out;
  EXPECT_TRUE(contains(out, "mean distance to artist0's closest")) << out;
  EXPECT_TRUE(contains(out, "spike at artist2:")) << out;
  EXPECT_TRUE(contains(out, "(topo_a)") || contains(out, "(trans)")) << out;  // the recorded operation
}

TEST_F(CompareCli, BadInputIsAClearErrorAndChangesNothing) {
  h_->must({"import-sequence", shared_data("workflows/scout-task/artist0").string(), "--path", "other.obj",
            "--branch", "other"});
  auto refs_before = h_->must({"branch"}).out;
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  std::vector<Case> cases{
      {{"compare", "artist0", "--path", "ship.obj"}, "two or more workflows"},
      {{"compare", "artist0", "nosuch", "--path", "ship.obj"}, "nosuch"},
      {{"compare", "artist0", "other", "--path", "ship.obj"}, "'other' has no 'ship.obj'"},
      {{"compare", "artist0", "artist1", "--path", "notes.txt"}, "not a mesh path"},
  };
  for (const auto& c : cases) {
    CliResult r = h_->run(c.args);
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, c.message)) << r.describe();
    EXPECT_TRUE(r.out.empty()) << r.describe();
  }
  EXPECT_EQ(h_->must({"branch"}).out, refs_before);
  EXPECT_TRUE(h_->must({"fsck"}).ok());
}

TEST_F(CompareCli, PicturesAndTheEmbeddingAreWritten) {
  fs::path heat = h_->io() / "heat.png", embed = h_->io() / "embed.png", finals = h_->io() / "finals.png";
  fs::path points = h_->io() / "embed.json";
  h_->must(args({"--heatmap", heat.string(), "--at", "artist0:40,artist2:60", "--embed", embed.string(), "--finals",
                 finals.string(), "--size", "800x240"}));
  auto img = core::render::read_png(heat);
  // Row and column 0 (the author's cube) start at the corner: distance 0 is black; the
  // author's colour runs along the top edge.
  const int origin = 22;
  EXPECT_EQ(img.at(origin, origin), (core::render::Rgba{0, 0, 0, 255}));
  EXPECT_EQ(img.at(origin + 5, 14), core::render::workflow_color(0));
  EXPECT_EQ(img.at(14, img.height - 20), core::render::workflow_color(4));
  auto e = core::render::read_png(embed);
  bool coloured[5] = {};
  for (int y = 0; y < e.height; ++y)
    for (int x = 0; x < e.width; ++x)
      for (size_t w = 0; w < 5; ++w) coloured[w] |= e.at(x, y) == core::render::workflow_color(w);
  for (size_t w = 0; w < 5; ++w) EXPECT_TRUE(coloured[w]) << "no dot of artist" << w;
  auto f = core::render::read_png(finals);
  EXPECT_EQ(f.width, 800);
  EXPECT_EQ(f.height, 240);
  h_->must(args({"--embed", points.string()}));
  Json p = Json::parse(read_whole_file(points));
  EXPECT_EQ(keys_of(p), (std::vector<std::string>{"points"}));
  ASSERT_EQ(p.at("points").size(), json_->at("distance").size());
  for (const Json& x : p.at("points")) EXPECT_EQ(x.size(), 3u);
  EXPECT_EQ(h_->run(args({"--embed", (h_->io() / "embed.txt").string()})).exit, kExitError);
  EXPECT_EQ(h_->run(args({"--at", "artist0:1"})).exit, kExitError);
}

TEST_F(CompareCli, TouchingListsCommitsPerWorkflow) {
  Json j = Json::parse(h_->must(args({"--touching", "1,1,1:0.5", "--json"})).out);
  EXPECT_EQ(keys_of(j), (std::vector<std::string>{"radius", "touching"}));
  EXPECT_EQ(j.at("radius").get<double>(), 0.5);
  ASSERT_EQ(j.at("touching").size(), 5u);
  for (size_t w = 0; w < 5; ++w) {
    const Json& t = j.at("touching").at(w);
    EXPECT_EQ(t.at("ref").get<std::string>(), kArtists[w]);
    for (const Json& c : t.at("commits")) {
      EXPECT_EQ(keys_of(c), (std::vector<std::string>{"index", "commit"}));
      EXPECT_EQ(c.at("commit"), json_->at("workflows").at(w).at("commits").at(size_t(c.at("index").get<double>())));
    }
  }
  EXPECT_TRUE(contains(h_->must(args({"--touching", "1,1,1"})).out, "artist3: ")) ;
  EXPECT_EQ(h_->run(args({"--touching", "1,1"})).exit, kExitError);
}

}  // namespace
}  // namespace mvcs::test
