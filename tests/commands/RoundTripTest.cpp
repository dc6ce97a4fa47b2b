// End-to-end round trips of every mesh file in shared/data through the real CLI:
// init, add, commit, delete, restore, compare with the original (shared/tools/mesh_equal.py
// --exact-order for OBJ/OFF/PLY), and check that the restored files are, to mvcs, exactly
// what was committed: status clean, nothing to commit, and re-adding them from scratch
// stores the same objects (the same tree id).
#include <gtest/gtest.h>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

bool tool_reads(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".obj" || ext == ".off" || ext == ".ply";
}

// The round trip for a set of files, in one fresh repository. Each file is copied to
// its path below shared/data (e.g. "meshes/c3d_beast.obj"), all are committed, then each
// is deleted, restored on its own with `mvcs restore FILE` and compared with its original;
// then the whole set must be, to mvcs, exactly what was committed.
void round_trip_all(const std::vector<fs::path>& files, size_t expected_at_least) {
  ASSERT_GE(files.size(), expected_at_least) << "shared data missing?";
  CliHarness h;
  h.init();
  std::vector<std::string> names;
  const fs::path data_root = shared_data("").lexically_normal();
  for (const auto& f : files) {
    std::string rel = f.lexically_normal().lexically_relative(data_root).generic_string();
    ASSERT_FALSE(rel.empty() || rel.rfind("..", 0) == 0) << f;
    names.push_back(rel);
    h.copy_in(f, rel);
  }
  const std::string top = names.front().substr(0, names.front().find('/'));

  CliResult add = h.run({"add", "."});
  ASSERT_EQ(add.exit, 0) << add.describe();
  {
    Json s = h.status_json();
    ASSERT_TRUE(s.is_object());
    ASSERT_EQ(s.at("staged").size(), files.size()) << "every file must be staged";
    for (const auto& c : s.at("staged")) EXPECT_EQ(c.at("kind").get<std::string>(), "mesh") << c.at("path").get<std::string>();
  }
  CliResult commit = h.run({"commit", "-q", "-m", "add meshes"});
  ASSERT_EQ(commit.exit, 0) << commit.describe();
  const std::string tree_before = h.json_of({"cat-object", "--json", "HEAD"}).at("tree").get<std::string>();

  // Delete every work file: status must see the deletions.
  for (const auto& n : names) h.remove(n);
  {
    Json s = h.status_json();
    ASSERT_TRUE(s.is_object());
    ASSERT_EQ(s.at("unstaged").size(), files.size()) << "deleting the files must show as unstaged changes";
    for (const auto& c : s.at("unstaged")) EXPECT_EQ(c.at("status").get<std::string>(), "deleted") << c.at("path").get<std::string>();
  }

  // Restore each file by name and compare it with its original.
  for (size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(files[i].string());
    CliResult restore = h.run({"restore", names[i]});
    ASSERT_EQ(restore.exit, 0) << restore.describe();
    ASSERT_TRUE(h.exists(names[i])) << "restore did not recreate " << names[i];
    if (tool_reads(files[i])) {
      CliResult eq = h.mesh_equal(files[i], h.path(names[i]), true);
      EXPECT_EQ(eq.exit, 0) << "restored mesh differs from the original\n" << eq.describe();
    }
  }

  // To mvcs the restored files are the committed ones.
  std::string why;
  EXPECT_TRUE(h.status_clean(&why)) << "status not clean after restore: " << why;
  CliResult st = h.run({"status"});
  EXPECT_EQ(st.exit, 0) << st.describe();
  EXPECT_TRUE(contains(st.out, "nothing to commit, working tree clean")) << st.describe();
  CliResult again = h.run({"commit", "-m", "again"});
  EXPECT_EQ(again.exit, kExitNo) << "re-committing the restored files must be 'nothing to commit'\n"
                                 << again.describe();
  EXPECT_TRUE(contains(again.out, "nothing to commit")) << again.describe();
  CliResult again_all = h.run({"commit", "-a", "-m", "again"});
  EXPECT_EQ(again_all.exit, kExitNo) << again_all.describe();

  // Staging the restored files from scratch (not trusting the index's stat data) stores
  // the same objects: the index equals HEAD again and the tree id is unchanged.
  CliResult unstage = h.run({"rm", "--cached", "-q", top});
  ASSERT_EQ(unstage.exit, 0) << unstage.describe();
  EXPECT_EQ(h.status_json().at("staged").size(), files.size()) << "rm --cached must stage deletions";
  CliResult readd = h.run({"add", "."});
  ASSERT_EQ(readd.exit, 0) << readd.describe();
  EXPECT_TRUE(h.status_clean(&why)) << "re-adding the restored files is a change: " << why;
  CliResult again2 = h.run({"commit", "-m", "again"});
  EXPECT_EQ(again2.exit, kExitNo) << "re-added restored files differ from the commit\n" << again2.describe();
  EXPECT_EQ(h.json_of({"cat-object", "--json", "HEAD"}).at("tree").get<std::string>(), tree_before);

  // `checkout HEAD -- PATH` writes the same bytes as `restore PATH`.
  std::vector<std::string> restored;
  for (const auto& n : names) {
    restored.push_back(h.read(n));
    h.remove(n);
  }
  CliResult co = h.run({"checkout", "HEAD", "--", top});
  ASSERT_EQ(co.exit, 0) << co.describe();
  for (size_t i = 0; i < names.size(); ++i) {
    SCOPED_TRACE(names[i]);
    ASSERT_TRUE(h.exists(names[i]));
    EXPECT_TRUE(h.read(names[i]) == restored[i]) << "checkout HEAD -- PATH wrote other bytes than restore";
  }
  EXPECT_TRUE(h.status_clean(&why)) << why;
  CliResult fsck = h.run({"fsck", "-q"});
  EXPECT_EQ(fsck.exit, 0) << fsck.describe();
}

TEST(RoundTripTest, SharedMeshes) {
  round_trip_all(shared_files("meshes", {".obj", ".ply", ".off"}), 19);
}

TEST(RoundTripTest, HistoryPrusaObjAndStl) {
  round_trip_all(shared_files("histories/prusa-i3_x-carriage", {".obj", ".stl"}), 28);
}

TEST(RoundTripTest, HistoryMendel90ObjAndStl) {
  round_trip_all(shared_files("histories/mendel90_sturdy_x_carriage", {".obj", ".stl"}), 22);
}

TEST(RoundTripTest, HistoryMinetestChest) {
  round_trip_all(shared_files("histories/minetest_game_chest_open", {".obj", ".stl"}), 4);
}

TEST(RoundTripTest, HistoryMinetestDoor) {
  round_trip_all(shared_files("histories/minetest_game_door_a", {".obj", ".stl"}), 5);
}

TEST(RoundTripTest, WorkflowBoxshipSample) {
  auto all = shared_files("workflows/boxship", {".obj"});
  ASSERT_GE(all.size(), 300u);
  auto sample = sample_every(all, all.size() / 14);  // ~15 files, first and last included
  round_trip_all(sample, 14);
}

TEST(RoundTripTest, WorkflowScoutTaskArtistsSample) {
  std::vector<fs::path> sample;
  for (int a = 0; a < 5; ++a) {
    auto all = shared_files("workflows/scout-task/artist" + std::to_string(a), {".obj"});
    ASSERT_GE(all.size(), 100u);
    sample.push_back(all.front());
    sample.push_back(all[all.size() / 2]);
    sample.push_back(all.back());
  }
  round_trip_all(sample, 15);
}

// Every version of an STL history under one path in one repository: each commit's
// version, checked out through the delta chain, is the original file to mvcs (copying
// the original over it is no change).
TEST(RoundTripTest, StlHistoryVersionsUnderOnePath) {
  CliHarness h;
  h.init();
  auto files = shared_files("histories/mendel90_sturdy_x_carriage", {".stl"});
  ASSERT_EQ(files.size(), 11u);
  std::vector<std::pair<std::string, fs::path>> versions;  // commit id, original file
  for (size_t i = 0; i < files.size(); ++i) {
    h.copy_in(files[i], "part.stl");
    ASSERT_EQ(h.run({"add", "part.stl"}).exit, 0);
    CliResult c = h.run({"commit", "-q", "-m", "v" + std::to_string(i + 1)});
    // Two versions may be the same mesh written differently: then nothing to commit.
    ASSERT_TRUE(c.exit == 0 || c.exit == kExitNo) << c.describe();
    if (c.exit == 0) versions.emplace_back(h.commit_ids().front(), files[i]);
  }
  ASSERT_GE(versions.size(), 8u);
  EXPECT_EQ(h.commit_ids().size(), versions.size());
  for (const auto& [id, original] : versions) {
    SCOPED_TRACE(id + " " + original.string());
    h.remove("part.stl");
    CliResult co = h.run({"checkout", id, "--", "part.stl"});
    ASSERT_EQ(co.exit, 0) << co.describe();
    ASSERT_TRUE(h.exists("part.stl"));
    EXPECT_EQ(h.status_json().at("unstaged").size(), 0u) << "checkout must leave the work file matching the index";
    h.copy_in(original, "part.stl");
    Json s = h.status_json();
    EXPECT_EQ(s.at("unstaged").size(), 0u) << "the checked-out version differs from " << original
                                        << ": " << h.run({"status", "--json"}).out;
  }
  CliResult fsck = h.run({"fsck"});
  EXPECT_EQ(fsck.exit, 0) << fsck.describe();
}

}  // namespace
}  // namespace mvcs::test
