// `mvcs diff --three-way BASE OURS THEIRS` end to end on merge_case.py triples: the
// summary and exit status (0 clean, 1 conflicts), the PNG at the asked size, files in
// other formats, and errors exiting 2.
#include <gtest/gtest.h>

#include "core/MeshFile.h"
#include "core/render/Image.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

fs::path make_case(CliHarness& h, const std::string& e1, const std::string& e2, int seed, bool overlap) {
  fs::path dir = h.io() / (e1 + e2 + std::to_string(seed) + (overlap ? "o" : ""));
  std::vector<std::string> gen{python3(), shared_tool("merge_case.py").string(), shared_data("meshes/c3d_spot.obj").string(),
                               dir.string(), e1, e2, std::to_string(seed)};
  if (overlap) gen.push_back("--overlap");
  CliResult g = h.run_program(gen);
  EXPECT_EQ(g.exit, 0) << g.describe();
  return dir;
}

TEST(DiffThreeWay, CleanCaseExitsZeroAndDrawsThePicture) {
  CliHarness h;
  fs::path d = make_case(h, "poke", "delete", 3, false);
  std::vector<std::string> files{(d / "base.obj").string(), (d / "ours.obj").string(), (d / "theirs.obj").string()};
  CliResult r = h.run({"diff", "--three-way", files[0], files[1], files[2]});
  EXPECT_EQ(r.exit, kExitOk) << r.describe();
  EXPECT_TRUE(contains(r.out, "1 edit groups in ours")) << r.out;
  EXPECT_TRUE(contains(r.out, "no conflicts")) << r.out;
  EXPECT_FALSE(contains(r.out, "CONFLICT")) << r.out;
  fs::path png = h.io() / "clean.png";
  r = h.run({"diff", "--three-way", files[0], files[1], files[2], "--image", png.string(), "--size", "640x360",
             "--view", "front"});
  EXPECT_EQ(r.exit, kExitOk) << r.describe();
  core::render::Image img = core::render::read_png(png);
  EXPECT_EQ(img.width, 640);
  EXPECT_EQ(img.height, 360);
  // Any format: the base as OFF, theirs as PLY.
  core::Mesh base = core::load_mesh_file(files[0]), theirs = core::load_mesh_file(files[2]);
  base.format = core::MeshFormat::Off;
  theirs.format = core::MeshFormat::Ply;
  theirs.encoding = core::Encoding::Ascii;
  theirs.ply = {};
  write_whole_file(h.io() / "base.off", core::write_mesh(base));
  write_whole_file(h.io() / "theirs.ply", core::write_mesh(theirs));
  r = h.run({"diff", "--three-way", (h.io() / "base.off").string(), files[1], (h.io() / "theirs.ply").string(), "-q"});
  EXPECT_EQ(r.exit, kExitOk) << r.describe();
  EXPECT_EQ(r.out, "");
}

TEST(DiffThreeWay, ConflictsExitOneAndAreListed) {
  CliHarness h;
  fs::path d = make_case(h, "sculpt", "poke", 3, true);
  fs::path png = h.io() / "conflict.png";
  CliResult r = h.run({"diff", "--three-way", (d / "base.obj").string(), (d / "ours.obj").string(),
                       (d / "theirs.obj").string(), "--image", png.string()});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.out, "CONFLICT 1: base ")) << r.out;
  EXPECT_TRUE(contains(r.out, " faces, box (")) << r.out;
  EXPECT_TRUE(contains(r.out, "1 conflicts")) << r.out;
  EXPECT_EQ(core::render::read_png(png).width, 1024);
}

TEST(DiffThreeWay, BadInputExitsTwo) {
  CliHarness h;
  fs::path d = make_case(h, "poke", "delete", 3, false);
  std::string b = (d / "base.obj").string(), o = (d / "ours.obj").string(), t = (d / "theirs.obj").string();
  CliResult r = h.run({"diff", "--three-way", b, o});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "three files")) << r.err;
  r = h.run({"diff", "--three-way", b, o, (d / "missing.obj").string()});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "missing.obj")) << r.err;
  write_whole_file(h.io() / "broken.obj", "v 0 0 0\nf 1 2 3\n");
  r = h.run({"diff", "--three-way", b, (h.io() / "broken.obj").string(), t});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "broken.obj")) << r.err;
  EXPECT_EQ(h.run({"diff", "--three-way", "--json", b, o, t}).exit, kExitError);
  EXPECT_EQ(h.run({"diff", "--three-way", "--no-index", b, o, t}).exit, kExitError);
  fs::path png = h.io() / "x.png";
  EXPECT_EQ(h.run({"diff", "--three-way", b, o, t, "--image", png.string(), "--size", "12"}).exit, kExitError);
  EXPECT_EQ(h.run({"diff", "--three-way", b, o, t, "--image", png.string(), "--view", "below"}).exit, kExitError);
  EXPECT_FALSE(fs::exists(png));
  r = h.run({"diff", "--three-way", b, o, t, "--image", (h.io() / "no-such-dir" / "x.png").string()});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  // The help names the form.
  EXPECT_TRUE(contains(h.run({"diff", "--help"}).out, "--three-way BASE OURS THEIRS"));
}

}  // namespace
}  // namespace mvcs::test
