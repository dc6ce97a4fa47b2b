// `mvcs merge`, `mvcs resolve` and the merge in progress end to end: merge_case.py's
// triples with known answers committed on two branches (apart and --same must merge to
// expected.obj, --overlap must stop), the status, resolve, continue and abort a user
// runs, and the usage errors.
#include <gtest/gtest.h>

#include "tests/commands/CliHarness.h"
#include "tests/commands/MergeCase.h"
#include "core/render/Image.h"

namespace mvcs::test {
namespace {

// Commits base on main, then ours on main and theirs on branch `other`, each with
// notes.txt set to the given text (unchanged when empty).
void commit_triple(CliHarness& h, const fs::path& dir, const std::string& path, const std::string& ours_notes = "",
                   const std::string& theirs_notes = "") {
  h.copy_in(dir / "base.obj", path);
  h.write("notes.txt", "base\n");
  h.must({"add", "."});
  h.must({"commit", "-q", "-m", "base"});
  h.must({"branch", "other"});
  h.copy_in(dir / "ours.obj", path);
  if (!ours_notes.empty()) h.write("notes.txt", ours_notes);
  h.must({"commit", "-q", "-a", "-m", "ours"});
  h.must({"switch", "-q", "other"});
  h.copy_in(dir / "theirs.obj", path);
  if (!theirs_notes.empty()) h.write("notes.txt", theirs_notes);
  h.must({"commit", "-q", "-a", "-m", "theirs"});
  h.must({"switch", "-q", "main"});
}

// Two meshes (one with quads and n-gons), every mode, with and without seams.
TEST(MergeCli, MergeCasesThroughTheRepository) {
  const std::vector<std::tuple<std::string, std::string, std::string, int>> cases{
      {"c3d_fandisk.obj", "sculpt", "delete", 2}, {"igl_horse_quad.obj", "poke", "sculpt", 5}};
  for (const auto& [mesh, e1, e2, seed] : cases)
    for (bool seams : {false, true})
      for (Mode mode : {Mode::Apart, Mode::Same, Mode::Overlap}) {
        SCOPED_TRACE(mesh + " " + e1 + "/" + e2 + " mode " + std::to_string(int(mode)) + (seams ? " seams" : ""));
        CliHarness h;
        h.init();
        fs::path dir = make_merge_case(h, mesh, e1, mode == Mode::Same ? e1 : e2, seed, mode, seams);
        commit_triple(h, dir, "part.obj");
        CliResult m = h.run({"merge", "other"});
        if (mode != Mode::Overlap) {
          ASSERT_EQ(m.exit, kExitOk) << m.describe();
          EXPECT_TRUE(contains(m.out, "Merge branch 'other'")) << m.out;
          CliResult eq = h.mesh_equal(h.path("part.obj"), dir / "expected.obj", false);
          EXPECT_EQ(eq.exit, 0) << eq.describe();
          EXPECT_TRUE(h.status_clean());
          EXPECT_EQ(h.log_json({"-n", "1"}).at(0).at("parents").size(), 2u);
        } else {
          ASSERT_EQ(m.exit, kExitNo) << "an overlap must conflict, never merge silently\n" << m.describe();
          Json s = h.status_json();
          ASSERT_TRUE(s.at("merge").is_object()) << h.run({"status", "--json"}).out;
          ASSERT_EQ(s.at("merge").at("unmerged").size(), 1u);
          EXPECT_EQ(s.at("merge").at("unmerged").at(0).at("path").get<std::string>(), "part.obj");
          EXPECT_GE(s.at("merge").at("unmerged").at(0).at("conflicts").size(), 1u);
          h.must({"merge", "--abort"});
          EXPECT_EQ(h.mesh_equal(h.path("part.obj"), dir / "ours.obj").exit, 0);
          EXPECT_TRUE(h.status_clean());
        }
        EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
      }
}

// What a user does with a conflict, from the README: merge, status, resolve one region,
// look, resolve the rest, continue; and the graph shows the merge.
TEST(MergeCli, ConflictStatusResolveContinue) {
  CliHarness h;
  h.init();
  fs::path dir = make_merge_case(h, "c3d_spot.obj", "sculpt", "delete", 3, Mode::Overlap, false);
  commit_triple(h, dir, "spot.obj", "ours\n", "theirs\n");  // and a blob both change differently

  CliResult m = h.run({"merge", "other"});
  ASSERT_EQ(m.exit, kExitNo) << m.describe();
  EXPECT_TRUE(contains(m.out, "CONFLICT (mesh)")) << m.out;
  EXPECT_TRUE(contains(m.out, "CONFLICT (content)")) << m.out;
  EXPECT_EQ(h.read("notes.txt"), "ours\n");
  EXPECT_EQ(h.read("notes.txt.theirs"), "theirs\n");
  CliResult st = h.must({"status"});
  EXPECT_TRUE(contains(st.out, "You are merging branch 'other'")) << st.out;
  EXPECT_TRUE(contains(st.out, "Unmerged paths:")) << st.out;
  EXPECT_TRUE(contains(st.out, "conflict 1: base ")) << st.out;
  EXPECT_FALSE(contains(st.out, "Untracked files")) << "notes.txt.theirs is the merge's\n" << st.out;
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0) << "a merge in progress is a sound repository";

  CliResult commit = h.run({"commit", "-m", "too early"});
  EXPECT_EQ(commit.exit, kExitError);
  EXPECT_TRUE(contains(commit.err, "merge is in progress")) << commit.err;
  CliResult early = h.run({"merge", "--continue"});
  EXPECT_EQ(early.exit, kExitNo);
  EXPECT_TRUE(contains(early.err, "unmerged")) << early.err;

  EXPECT_EQ(h.run({"resolve", "spot.obj", "--conflict", "99=theirs"}).exit, kExitError);
  EXPECT_EQ(h.run({"resolve", "spot.obj", "--conflict", "one=theirs"}).exit, kExitError);
  EXPECT_EQ(h.run({"resolve", "spot.obj"}).exit, kExitError);
  EXPECT_EQ(h.run({"resolve", "notes.txt", "--conflict", "1=ours"}).exit, kExitError);
  CliResult r = h.must({"resolve", "spot.obj", "--theirs"});
  EXPECT_TRUE(contains(r.out, "Resolved spot.obj")) << r.out;
  h.must({"resolve", "notes.txt", "--theirs"});
  EXPECT_EQ(h.read("notes.txt"), "theirs\n");
  EXPECT_FALSE(h.exists("notes.txt.theirs"));
  CliResult c = h.must({"merge", "--continue"});
  EXPECT_TRUE(contains(c.out, "Merge branch 'other'")) << c.out;
  EXPECT_TRUE(h.status_clean());
  CliResult graph = h.must({"log", "--oneline", "--graph"});
  // git's drawing: the merge row padded to the width of the row that opens its lane.
  std::vector<std::string> rows = split_lines(graph.out);
  ASSERT_GE(rows.size(), 5u) << graph.out;
  EXPECT_EQ(rows[0].substr(0, 4), "*   ") << graph.out;
  EXPECT_EQ(rows[1], "|\\  ") << graph.out;
  EXPECT_TRUE(contains(graph.out, "\n|/  \n")) << graph.out;
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

// The three-way picture of a merge, clean or stopped; a bad --size refuses before merging.
TEST(MergeCli, ImageOfTheMerge) {
  CliHarness h;
  h.init();
  commit_triple(h, make_merge_case(h, "c3d_spot.obj", "sculpt", "delete", 3, Mode::Overlap, false), "spot.obj");
  CliResult bad = h.run({"merge", "other", "--image", (h.io() / "x.png").string(), "--size", "0x0"});
  EXPECT_EQ(bad.exit, kExitError) << bad.describe();
  EXPECT_FALSE(h.status_json().at("merge").is_object()) << "a refused --size must not start the merge";
  CliResult m = h.run({"merge", "other", "--image", (h.io() / "conflict.png").string(), "--size", "800x600"});
  EXPECT_EQ(m.exit, kExitNo) << m.describe();
  EXPECT_TRUE(contains(m.out, "wrote ")) << m.out;
  core::render::Image img = core::render::read_png(h.io() / "conflict.png");
  EXPECT_EQ(img.width, 800);
  EXPECT_EQ(img.height, 600);
  size_t yellow = 0;
  for (size_t i = 0; i + 3 < img.rgba.size(); i += 4)
    yellow += img.rgba[i] > 200 && img.rgba[i + 1] > 170 && img.rgba[i + 2] < 90;
  EXPECT_GT(yellow, 1000u) << "the conflict is drawn in yellow";
  h.must({"merge", "--abort"});
  EXPECT_EQ(h.run({"merge", "--continue", "--image", "x.png"}).exit, kExitError);
}

TEST(MergeCli, UsageAndRefusals) {
  CliHarness h;
  h.init();
  for (const char* cmd : {"merge", "resolve"}) {
    CliResult help = h.must({cmd, "--help"});
    EXPECT_TRUE(contains(help.out, "--")) << help.out;
  }
  EXPECT_TRUE(contains(h.must({"merge", "--help"}).out, "--abort"));
  EXPECT_TRUE(contains(h.must({"resolve", "--help"}).out, "--conflict"));
  EXPECT_EQ(h.run({"merge"}).exit, kExitError);
  EXPECT_EQ(h.run({"merge", "x", "--abort"}).exit, kExitError);
  EXPECT_EQ(h.run({"merge", "--abort"}).exit, kExitError);  // nothing in progress
  EXPECT_EQ(h.run({"merge", "-X", "mine", "x"}).exit, kExitError);
  commit_triple(h, make_merge_case(h, "c3d_spot.obj", "sculpt", "poke", 4, Mode::Apart, false), "part.obj");
  EXPECT_EQ(h.run({"merge", "nosuch"}).exit, kExitError);
  h.write("part.obj", "v 0 0 0\nf 1 1 9\n");  // a local change in the way
  CliResult refused = h.run({"merge", "other"});
  EXPECT_EQ(refused.exit, kExitError);
  EXPECT_TRUE(contains(refused.err, "part.obj")) << refused.err;
  EXPECT_EQ(h.read("part.obj"), "v 0 0 0\nf 1 1 9\n");
  EXPECT_FALSE(h.status_json().at("merge").is_object());
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

}  // namespace
}  // namespace mvcs::test
