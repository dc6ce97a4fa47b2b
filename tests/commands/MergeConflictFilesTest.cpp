// Conflicts an artist can see (issue 13, item 4), end to end: a conflicted OBJ holds both
// sides in groups mvcs-conflict-N-ours / -theirs; `add` refuses it until one side is
// gone; PLY/OFF/STL get theirs' region in PATH.conflict-N-theirs.EXT, listed by status,
// skipped by `add .` and removed by resolve and abort; `checkout --merge` re-creates a
// conflict after it was resolved.
#include <gtest/gtest.h>

#include <sstream>

#include "tests/commands/CliHarness.h"
#include "tests/commands/ConflictGroups.h"
#include "tests/commands/MergeCase.h"

namespace mvcs::test {
namespace {

// Commits base on main, ours on main and theirs on branch `other`.
void commit_triple(CliHarness& h, const std::string& base, const std::string& ours, const std::string& theirs,
                   const std::string& path) {
  h.write(path, base);
  h.must({"add", path});
  h.must({"commit", "-q", "-m", "base"});
  h.must({"branch", "other"});
  h.write(path, ours);
  h.must({"commit", "-q", "-a", "-m", "ours"});
  h.must({"switch", "-q", "other"});
  h.write(path, theirs);
  h.must({"commit", "-q", "-a", "-m", "theirs"});
  h.must({"switch", "-q", "main"});
}

struct Overlap {
  std::string base, ours, theirs;
};
Overlap overlap_case(CliHarness& h) {
  fs::path dir = make_merge_case(h, "c3d_spot.obj", "sculpt", "delete", 3, Mode::Overlap, false);
  return {read_whole_file(dir / "base.obj"), read_whole_file(dir / "ours.obj"), read_whole_file(dir / "theirs.obj")};
}

size_t count_lines(const std::string& text, const std::string& line) {
  size_t n = 0;
  for (const std::string& l : split_lines(text)) n += l == line;
  return n;
}

// An OBJ of positions and faces as OFF.
std::string as_off(const std::string& obj) {
  ObjGeometry g = obj_geometry(obj);
  std::string out = "OFF\n" + std::to_string(g.vertex_lines.size()) + " " + std::to_string(g.faces.size()) + " 0\n";
  for (const auto& v : g.vertex_lines) out += v.substr(2) + "\n";
  for (const auto& f : g.faces) {
    out += std::to_string(f.size());
    for (size_t c : f) out += " " + std::to_string(c);
    out += "\n";
  }
  return out;
}

// The overlap at `path` (as OFF files when `off`), merged in a new repository: stopped on
// its conflict, with the merge's result in *merge.
Overlap conflicted(CliHarness& h, const std::string& path, bool off, CliResult* merge) {
  h.init();
  Overlap x = overlap_case(h);
  auto file = [&](const std::string& obj) { return off ? as_off(obj) : obj; };
  commit_triple(h, file(x.base), file(x.ours), file(x.theirs), path);
  *merge = h.run({"merge", "other"});
  EXPECT_EQ(merge->exit, kExitNo) << merge->describe();
  return x;
}

TEST(MergeConflictFiles, AConflictedObjShowsBothSidesAndAddWaitsForOneToGo) {
  CliHarness h;
  CliResult m;
  conflicted(h, "spot.obj", false, &m);
  EXPECT_TRUE(contains(m.out, "mvcs-conflict-N-ours")) << m.out;
  const std::string conflicted = h.read("spot.obj");
  EXPECT_EQ(count_lines(conflicted, "g mvcs-conflict-1-ours"), 1u) << "ours' side of conflict 1 is one group";
  EXPECT_EQ(count_lines(conflicted, "g mvcs-conflict-1-theirs"), 1u);

  // Unedited, it still has both sides: add refuses and stages nothing.
  CliResult add = h.run({"add", "spot.obj"});
  EXPECT_EQ(add.exit, kExitNo) << add.describe();
  EXPECT_TRUE(contains(add.err, "conflict 1 still has both sides")) << add.err;
  EXPECT_TRUE(contains(add.err, "mvcs-conflict-1-theirs")) << add.err;
  EXPECT_EQ(h.status_json().at("merge").at("unmerged").size(), 1u);
  EXPECT_EQ(h.run({"merge", "--continue"}).exit, kExitNo);

  // The artist deletes theirs' side and saves: the file is the merge with ours there.
  h.write("spot.obj", without_side(conflicted, "theirs"));
  h.must({"add", "spot.obj"});
  h.must({"merge", "--continue"});
  EXPECT_TRUE(h.status_clean());
  EXPECT_EQ(h.must({"show", "HEAD:spot.obj"}).out, without_side(conflicted, "theirs"));
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST(MergeConflictFiles, KeepingTheirsSideLeavesItAttached) {
  CliHarness h;
  CliResult m;
  conflicted(h, "spot.obj", false, &m);
  const std::string kept_theirs = without_side(h.read("spot.obj"), "ours");
  // The same choice through resolve, for comparison.
  h.must({"resolve", "spot.obj", "--theirs"});
  const fs::path resolved = h.io() / "resolved.obj";
  write_whole_file(resolved, used_geometry(h.read("spot.obj")));
  write_whole_file(h.io() / "kept.obj", used_geometry(kept_theirs));
  // Same faces by corner positions: theirs' side shares the rim vertices with the rest.
  CliResult eq = h.mesh_equal(h.io() / "kept.obj", resolved, false);
  EXPECT_EQ(eq.exit, 0) << eq.describe();
}

TEST(MergeConflictFiles, CheckoutMergeRecreatesAResolvedConflict) {
  CliHarness h;
  CliResult m;
  conflicted(h, "spot.obj", false, &m);
  const std::string conflicted = h.read("spot.obj");
  h.must({"resolve", "spot.obj", "--conflict", "1=theirs"});
  EXPECT_TRUE(h.status_json().at("merge").at("unmerged").empty());
  EXPECT_EQ(h.run({"resolve", "spot.obj", "--ours"}).exit, kExitError) << "settled: nothing to resolve";
  CliResult c = h.must({"checkout", "--merge", "spot.obj"});
  EXPECT_TRUE(contains(c.out, "Recreated 1 merge conflict")) << c.out;
  EXPECT_EQ(h.read("spot.obj"), conflicted);
  ASSERT_EQ(h.status_json().at("merge").at("unmerged").size(), 1u);
  h.must({"resolve", "spot.obj", "--ours"});
  h.must({"merge", "--continue"});
  EXPECT_TRUE(h.status_clean());
  EXPECT_EQ(h.run({"checkout", "--merge", "spot.obj"}).exit, kExitError) << "no merge in progress";
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST(MergeConflictFiles, FormatsWithoutGroupsGetTheirsRegionBesideTheFile) {
  CliHarness h;
  CliResult m;
  Overlap x = conflicted(h, "models/spot.off", true, &m);
  const std::string side = "models/spot.conflict-1-theirs.off";
  ASSERT_TRUE(h.exists(side)) << m.out;
  EXPECT_TRUE(contains(m.out, side)) << m.out;
  CliResult st = h.must({"status"});
  EXPECT_TRUE(contains(st.out, "theirs in " + side)) << st.out;
  EXPECT_FALSE(contains(st.out, "Untracked files")) << st.out;
  Json u = h.status_json().at("merge").at("unmerged").at(0);
  EXPECT_EQ(u.at("conflict_files").at(0).get<std::string>(), side);

  // add refuses while theirs' side is still there; `add .` never stages it.
  CliResult add = h.run({"add", "."});
  EXPECT_EQ(add.exit, kExitNo) << add.describe();
  EXPECT_TRUE(contains(add.err, side)) << add.err;
  fs::remove(h.path(side));
  h.must({"add", "."});
  EXPECT_TRUE(h.status_json().at("merge").at("unmerged").empty());

  // checkout --merge brings the side file back; abort removes it.
  h.must({"checkout", "--merge", "models/spot.off"});
  EXPECT_TRUE(h.exists(side));
  h.must({"merge", "--abort"});
  EXPECT_FALSE(h.exists(side));
  EXPECT_EQ(h.read("models/spot.off"), as_off(x.ours));
  EXPECT_TRUE(h.status_clean());
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST(MergeConflictFiles, ResolveRemovesTheConflictFiles) {
  CliHarness h;
  CliResult m;
  conflicted(h, "spot.off", true, &m);
  ASSERT_TRUE(h.exists("spot.conflict-1-theirs.off"));
  h.must({"resolve", "spot.off", "--theirs"});
  EXPECT_FALSE(h.exists("spot.conflict-1-theirs.off"));
  h.must({"merge", "--continue"});
  EXPECT_TRUE(h.status_clean());
}

}  // namespace
}  // namespace mvcs::test
