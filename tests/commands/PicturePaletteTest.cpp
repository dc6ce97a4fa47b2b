// One palette (core/render/Palette.h) in every picture: a kind of change has the same
// colour in each picture that shows it. Read back from the legend swatches of the PNGs
// the commands write: the two-way diff, the three-way diff, the summary and blame.
#include <gtest/gtest.h>

#include <set>

#include "core/render/Image.h"
#include "core/render/Palette.h"
#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

using namespace core::render;

// The inside of the legend's swatch in row `row` (the legend is boxed at (10, 10) with
// 6 pixels of padding, 14-pixel swatches, 20 pixels a row).
Rgba swatch(const Image& img, int row) { return img.at(23, 23 + 20 * row); }

constexpr const char* kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n";

TEST(PicturePalette, DiffPicturesShareTheColoursOfEachKindOfChange) {
  CliHarness h;
  h.write("base.obj", kQuad);
  h.write("ours.obj", std::string(kQuad) + "v 2 0 0\nf 2 5 3\n");  // adds a face
  h.write("theirs.obj", "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\n");  // deletes one
  fs::path two = h.io() / "two.png", three = h.io() / "three.png";
  CliResult d = h.run({"diff", "--no-index", "base.obj", "ours.obj", "--image", two.string()});
  ASSERT_EQ(d.exit, kExitNo) << d.describe();
  Image a = read_png(two);
  EXPECT_EQ(swatch(a, 0), kDeletedRed);
  EXPECT_EQ(swatch(a, 1), kAddedGreen);
  EXPECT_EQ(swatch(a, 2), kMovedBlue);
  CliResult t = h.run({"diff", "--three-way", "base.obj", "ours.obj", "theirs.obj", "--image", three.string()});
  ASSERT_EQ(t.exit, kExitOk) << t.describe();
  Image b = read_png(three);
  EXPECT_EQ(swatch(b, 0), kOursAddedGreen);
  EXPECT_EQ(swatch(b, 1), kTheirsDeletedRed);
}

TEST(PicturePalette, SummaryAddsInTheDiffsGreen) {
  CliHarness h;
  h.init();
  h.must({"import-sequence", shared_data("workflows/scout-task/artist4").string()});
  fs::path dir = h.io() / "shots";
  h.must({"summarize", "artist4.obj", "--steps", "2", "--images", dir.string()});
  Image step = read_png(dir / "step_01.png");
  EXPECT_EQ(swatch(step, 0), kAddedGreen);
  EXPECT_EQ(swatch(step, 1), kStrongChangeGold);
}

TEST(PicturePalette, BlameRunsTheAgeRamp) {
  CliHarness h;
  h.init();
  for (int s : {20, 306}) {
    h.copy_in(boxship(s), "ship.obj");
    h.must({"add", "ship.obj"});
    h.must({"commit", "-q", "-m", "step " + std::to_string(s)});
  }
  h.must({"blame", "ship.obj", "--image", (h.io() / "blame.png").string()});
  Image img = read_png(h.io() / "blame.png");
  std::set<std::array<int, 3>> rows, ramp;
  for (int r = 0; r < 2; ++r) {
    Rgba c = swatch(img, r);
    rows.insert({c.r, c.g, c.b});
  }
  for (double t : {0.0, 1.0}) {
    Rgba c = age_color(t);
    ramp.insert({c.r, c.g, c.b});
  }
  EXPECT_EQ(rows, ramp);
}

}  // namespace
}  // namespace mvcs::test
