// One palette (core/render/Palette.h) in every picture: a kind of change has the same
// colour in each picture that shows it, read back from the PNGs the commands write (the
// two-way diff, the three-way diff, the summary and blame) by their pixels.
#include <gtest/gtest.h>

#include <set>

#include "core/render/Image.h"
#include "core/render/Palette.h"
#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"
#include "tests/core/render/PaletteCounts.h"

namespace mvcs::test {
namespace {

using namespace core::render;

constexpr const char* kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";

TEST(PicturePalette, DiffPicturesShareTheColoursOfEachKindOfChange) {
  CliHarness h;
  h.write("base.obj", kQuad);
  h.write("ours.obj", std::string(kQuad) + "v 2 0 0\nf 2 5 3\n");  // adds a face
  h.write("theirs.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\n");  // deletes one
  fs::path two = h.io() / "two.png", three = h.io() / "three.png", gone = h.io() / "gone.png";
  CliResult d = h.run({"diff", "--no-index", "base.obj", "ours.obj", "--image", two.string()});
  ASSERT_EQ(d.exit, kExitNo) << d.describe();
  auto a = count_hues(read_png(two), {}, kTwoWayHues);
  EXPECT_GT(a[Hue::Added], 2000u);
  EXPECT_EQ(a[Hue::Deleted] + a[Hue::Moved] + a[Hue::Attributes], 0u) << "only what the diff has";
  CliResult g = h.run({"diff", "--no-index", "base.obj", "theirs.obj", "--image", gone.string()});
  ASSERT_EQ(g.exit, kExitNo) << g.describe();
  auto c = count_hues(read_png(gone), {}, kTwoWayHues);
  EXPECT_GT(c[Hue::Deleted], 2000u);
  EXPECT_EQ(c[Hue::Added] + c[Hue::Moved], 0u);
  CliResult t = h.run({"diff", "--three-way", "base.obj", "ours.obj", "theirs.obj", "--image", three.string()});
  ASSERT_EQ(t.exit, kExitOk) << t.describe();
  auto b = count_hues(read_png(three), {}, kThreeWayHues);
  EXPECT_GT(b[Hue::Ours], 2000u) << "ours' added face, on ours and merged";
  EXPECT_GT(b[Hue::Theirs], 1000u) << "theirs' deleted face, on base";
  EXPECT_EQ(b[Hue::Conflict], 0u);
}

TEST(PicturePalette, SummaryAddsInTheDiffsColourGhostsWhatAStepDeletedAndSharesOneScale) {
  CliHarness h;
  h.init();
  h.must({"import-sequence", shared_data("workflows/scout-task/artist4").string()});
  fs::path dir = h.io() / "shots";
  // Three steps: +6 -0 faces (the first cube), +67 -6 (the cube is cut up), +218 -67.
  h.must({"summarize", "artist4.obj", "--steps", "3", "--images", dir.string()});
  auto first = count_hues(read_png(dir / "step_01.png"), {}, kTwoWayHues);
  EXPECT_GT(first[Hue::Added], 5000u);
  EXPECT_EQ(first[Hue::Deleted], 0u) << "nothing deleted, no ghost";
  for (const char* step : {"step_02.png", "step_03.png"}) {
    auto n = count_hues(read_png(dir / step), {}, kTwoWayHues);
    EXPECT_GT(n[Hue::Deleted], 400u) << step << ": the deleted faces' wire ghost";
    EXPECT_GT(n[Hue::Added], 5000u) << step;
  }
  // One camera and scale for all steps: the first step's cube is drawn at the scale of
  // the whole level, small, where a camera of its own would fill the panel with it.
  EXPECT_LT(double(first[Hue::Added]), 0.15 * 800 * 600);
}

TEST(PicturePalette, BlameRunsTheAgeRampFlat) {
  CliHarness h;
  h.init();
  for (int s : {20, 306}) {
    h.copy_in(boxship(s), "ship.obj");
    h.must({"add", "ship.obj"});
    h.must({"commit", "-q", "-m", "step " + std::to_string(s)});
  }
  h.must({"blame", "ship.obj", "--image", (h.io() / "blame.png").string()});
  Image img = read_png(h.io() / "blame.png");
  // Flat: faces are their commit's colour at 85% to 100% brightness, the oldest's and
  // the newest's, and nothing between them.
  auto near = [](Rgba c, Rgba age) {
    for (double s = 0.85; s <= 1.001; s += 0.005)
      if (std::abs(c.r - s * age.r) < 2.5 && std::abs(c.g - s * age.g) < 2.5 && std::abs(c.b - s * age.b) < 2.5) return true;
    return false;
  };
  // Step 20's commit still owns one face of step 306's ship, the newest the other 564.
  size_t between = 0;
  for (auto [t, least] : {std::pair{0.0, 20u}, {1.0, 20000u}}) {
    size_t flat = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) flat += near(img.at(x, y), age_color(t));
    EXPECT_GT(flat, least) << "age " << t;
  }
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) between += near(img.at(x, y), age_color(0.5));
  EXPECT_LT(between, 50u) << "two commits, two colours";
}

}  // namespace
}  // namespace mvcs::test
