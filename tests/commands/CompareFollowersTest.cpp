// End to end, on workflows recorded here with Blender's own operators
// (../shared/tools/blender_workflow.py): an author and artists who follow the author's
// task step by step, each with their own magnitudes and pace, until the recorder makes
// them deviate. Where they follow, the ground truth of cross-workflow scrubbing is known:
// the author's k-th operation is the artist's k-th, snapshot for snapshot. `compare
// --closest` must find exactly that snapshot (or one identical to it).
#include <gtest/gtest.h>

#include <memory>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

constexpr const char* kBlender = "/usr/bin/blender";
constexpr int kTask = 21, kSteps = 300;
// Artists the recorder lets follow the task for 39 operations (of the author's 64 mesh
// changes): artist values whose own random choices make no deviation early on.
const std::vector<int> kFollowers{8, 10, 16};

// The operations that changed the mesh, in order (steps.jsonl without camera, visibility
// and selection steps): one snapshot each.
std::vector<std::string> mesh_operations(const fs::path& dir) {
  std::vector<std::string> ops;
  for (const std::string& line : split_lines(read_whole_file(dir / "steps.jsonl"))) {
    Json step = Json::parse(line);
    std::string tag = step.at("tag").get<std::string>();
    if (tag != "cam" && tag != "vis" && tag != "select") ops.push_back(step.at("op").get<std::string>());
  }
  return ops;
}

class CompareFollowers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    h_ = std::make_unique<CliHarness>();
    ASSERT_TRUE(fs::exists(kBlender)) << "Blender 3.4 is needed to record workflows: bash scripts/setup.sh --tests";
    h_->init();
    std::vector<int> artists{0};  // the author, then the followers
    artists.insert(artists.end(), kFollowers.begin(), kFollowers.end());
    for (int artist : artists) {
      fs::path dir = h_->io() / ("artist" + std::to_string(artist));
      CliOptions o;
      o.timeout_seconds = 300;
      // The author makes no mistakes; a follower who makes one skips the step it undoes.
      CliResult r = h_->run_program({kBlender, "-b", "--factory-startup", "--python",
                                     shared_tool("blender_workflow.py").string(), "--", dir.string(),
                                     std::to_string(kTask), std::to_string(kSteps), "0", std::to_string(artist)},
                                    o);
      ASSERT_EQ(r.exit, 0) << r.describe();
      h_->must({"import-sequence", dir.string(), "--path", "ship.obj", "--branch", "artist" + std::to_string(artist)});
    }
  }
  static void TearDownTestSuite() { h_.reset(); }
  static std::unique_ptr<CliHarness> h_;
};
std::unique_ptr<CliHarness> CompareFollowers::h_;

TEST_F(CompareFollowers, ClosestIsTheSnapshotOfTheSameStepWhereArtistsFollow) {
  std::vector<std::string> compare{"compare", "artist0"};
  for (int a : kFollowers) compare.push_back("artist" + std::to_string(a));
  compare.insert(compare.end(), {"--path", "ship.obj"});
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> a = compare;
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  Json all = Json::parse(h_->must(with({"--json"})).out);
  const Json& d = all.at("distance");
  std::vector<size_t> first{0};
  for (const Json& wf : all.at("workflows")) first.push_back(first.back() + wf.at("commits").size());
  const std::vector<std::string> author = mesh_operations(h_->io() / "artist0");
  ASSERT_EQ(author.size(), first[1]);
  std::vector<size_t> followed;  // per follower: how many of the author's operations it follows
  for (int a : kFollowers) {
    std::vector<std::string> ops = mesh_operations(h_->io() / ("artist" + std::to_string(a)));
    size_t k = 0;
    while (k < ops.size() && k < author.size() && ops[k] == author[k]) ++k;
    EXPECT_GE(k, 30u) << "artist" << a << " no longer follows the task: the recorder changed";
    followed.push_back(k);
  }
  const size_t upto = *std::max_element(followed.begin(), followed.end());
  for (size_t n = 0; n < upto; ++n) {
    Json c = Json::parse(h_->must(with({"--closest", "artist0:" + std::to_string(n), "--json"})).out);
    for (size_t k = 0; k < kFollowers.size(); ++k) {
      if (n >= followed[k]) continue;
      const size_t w = k + 1, i = size_t(c.at("closest").at(k).at("index").get<double>());
      // The same step, or a snapshot exactly as far (an operation that changed nothing).
      EXPECT_TRUE(i == n || d.at(n).at(first[w] + i) == d.at(n).at(first[w] + n))
          << "artist" << kFollowers[k] << "'s step " << i << " for the author's " << n;
    }
  }
}

}  // namespace
}  // namespace mvcs::test
