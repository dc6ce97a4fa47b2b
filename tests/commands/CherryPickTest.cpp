// `mvcs cherry-pick` end to end, beside `git cherry-pick` on a text file: a mesh commit
// from another branch lands on a mesh changed since, region by region (merge_case.py's
// apart edits, whose merge is known), as one new commit with one parent and the picked
// commit's author and message; an overlapping edit stops as git stops (exit 1, the pick
// in progress in status), and --abort and --continue end it.
#include <gtest/gtest.h>

#include "tests/commands/CliHarness.h"
#include "tests/commands/GitSandbox.h"
#include "tests/commands/MergeCase.h"

namespace mvcs::test {
namespace {

const std::vector<std::pair<std::string, std::string>> kOtherAuthor = {{"MVCS_AUTHOR_NAME", "Other Artist"},
                                                                         {"MVCS_AUTHOR_EMAIL", "other@example.com"}};

// base on main; ours on main; theirs (by Other Artist) on `other`; back on main.
void commit_triple(CliHarness& h, const fs::path& dir) {
  h.copy_in(dir / "base.obj", "part.obj");
  h.must({"add", "part.obj"});
  h.must({"commit", "-q", "-m", "base"});
  h.must({"branch", "other"});
  h.copy_in(dir / "ours.obj", "part.obj");
  h.must({"commit", "-q", "-a", "-m", "ours"});
  h.must({"switch", "-q", "other"});
  h.copy_in(dir / "theirs.obj", "part.obj");
  CliOptions other;
  other.env = kOtherAuthor;
  h.must({"commit", "-q", "-a", "-m", "theirs"}, other);
  h.must({"switch", "-q", "main"});
}

// The same history in git: lines 2 (ours) and 19 (theirs) of a 20-line file, or line 10
// on both sides when `overlap`.
void git_triple(GitSandbox& git, bool overlap) {
  std::string text;
  for (int i = 1; i <= 20; ++i) text += "line " + std::to_string(i) + "\n";
  git.write("a.txt", text);
  git.commit_all("base");
  git.must({"branch", "other"});
  auto edit = [&](int line, const std::string& word) {
    std::string t;
    for (int i = 1; i <= 20; ++i) t += (i == line ? word : "line " + std::to_string(i)) + "\n";
    git.write("a.txt", t);
  };
  edit(overlap ? 10 : 2, "ours");
  git.commit_all("ours");
  git.must({"switch", "-q", "other"});
  edit(overlap ? 10 : 19, "theirs");
  git.must({"add", "-A"});
  CliResult c = git.run({"commit", "-q", "-m", "theirs"},
                        git.options("", {{"GIT_AUTHOR_NAME", "Other Artist"}, {"GIT_AUTHOR_EMAIL", "other@example.com"}}));
  ASSERT_EQ(c.exit, 0) << c.describe();
  git.must({"switch", "-q", "main"});
}

TEST(CherryPickCli, AMeshCommitLandsRegionByRegionAsGitsPickDoes) {
  CliHarness h;
  GitSandbox git(h);
  h.init();
  fs::path dir = make_merge_case(h, "c3d_spot.obj", "sculpt", "poke", 4, Mode::Apart, false);
  commit_triple(h, dir);
  git_triple(git, false);
  std::string ours_head = h.commit_ids()[0];

  CliResult g = git.run({"cherry-pick", "other"});
  CliResult m = h.run({"cherry-pick", "other"});
  ASSERT_EQ(g.exit, 0) << g.describe();
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  // git: "Auto-merging a.txt", "[main 1a2b3c4] theirs", then the stat.
  EXPECT_TRUE(contains(g.out, "Auto-merging a.txt\n[main ")) << g.out;
  EXPECT_TRUE(contains(m.out, "Auto-merging part.obj (mesh regions)\n[main ")) << m.out;
  EXPECT_TRUE(contains(g.out, "] theirs\n")) << g.out;
  EXPECT_TRUE(contains(m.out, "] theirs\n")) << m.out;

  CliResult eq = h.mesh_equal(h.path("part.obj"), dir / "expected.obj", false);
  EXPECT_EQ(eq.exit, 0) << "both edits, as the merge of the two would have them\n" << eq.describe();
  EXPECT_TRUE(h.status_clean());
  Json c = h.log_json({"-n", "1"}).at(0);
  ASSERT_EQ(c.at("parents").size(), 1u) << "a pick is no merge";
  EXPECT_EQ(c.at("parents").at(0).get<std::string>(), ours_head);
  EXPECT_EQ(c.at("author").at("name").get<std::string>(), "Other Artist") << "git keeps the picked commit's author";
  EXPECT_EQ(c.at("committer").at("name").get<std::string>(), kAuthorName);
  EXPECT_EQ(c.at("message").get<std::string>(), "theirs\n");
  CliResult gl = git.must({"log", "-1", "--format=%P|%an|%cn|%s"});
  EXPECT_EQ(gl.out.substr(0, gl.out.find('|')).find(' '), std::string::npos) << "git: one parent\n" << gl.out;
  EXPECT_TRUE(contains(gl.out, "|Other Artist|Test User|theirs")) << gl.out;

  // Picking it again: the change is there already. git stops ("empty"), exit 1.
  CliResult again = h.run({"cherry-pick", "other"});
  CliResult gagain = git.run({"cherry-pick", "other"});
  EXPECT_EQ(gagain.exit, 1) << gagain.describe();
  EXPECT_EQ(again.exit, kExitNo) << again.describe();
  EXPECT_TRUE(contains(again.out, "is now empty")) << again.describe();
  EXPECT_TRUE(contains(gagain.err, "is now empty")) << gagain.describe();
  EXPECT_EQ(h.commit_ids().size(), 3u) << "nothing committed";
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST(CherryPickCli, AnOverlapStopsAsGitStopsThenAbortOrContinue) {
  CliHarness h;
  GitSandbox git(h);
  h.init();
  fs::path dir = make_merge_case(h, "c3d_spot.obj", "sculpt", "delete", 3, Mode::Overlap, false);
  commit_triple(h, dir);
  git_triple(git, true);
  std::string head = h.commit_ids()[0];

  CliResult g = git.run({"cherry-pick", "other"});
  CliResult m = h.run({"cherry-pick", "other"});
  EXPECT_EQ(g.exit, 1) << g.describe();
  EXPECT_EQ(m.exit, kExitNo) << m.describe();
  EXPECT_TRUE(contains(g.out, "CONFLICT (content)")) << g.describe();
  EXPECT_TRUE(contains(m.out, "CONFLICT (mesh)")) << m.describe();
  EXPECT_TRUE(contains(g.err, "could not apply ")) << g.describe();
  EXPECT_TRUE(contains(m.err, "could not apply ")) << m.describe();
  EXPECT_TRUE(contains(m.err, "mvcs cherry-pick --continue")) << m.describe();
  EXPECT_TRUE(contains(git.must({"status"}).out, "You are currently cherry-picking commit"));
  EXPECT_TRUE(contains(h.must({"status"}).out, "You are currently cherry-picking commit"));
  CliResult commit = h.run({"commit", "-m", "x"});
  EXPECT_EQ(commit.exit, kExitError);
  EXPECT_TRUE(contains(commit.err, "cherry-pick is in progress")) << commit.describe();

  // --abort: everything as before, in both.
  EXPECT_EQ(git.run({"cherry-pick", "--abort"}).exit, 0);
  EXPECT_EQ(h.run({"cherry-pick", "--abort"}).exit, kExitOk);
  EXPECT_EQ(h.commit_ids()[0], head);
  EXPECT_EQ(h.mesh_equal(h.path("part.obj"), dir / "ours.obj").exit, 0);
  EXPECT_TRUE(h.status_clean());
  EXPECT_EQ(git.must({"status", "--porcelain"}).out, "");

  // Again, settled with theirs, then --continue: one commit, one parent, their author.
  EXPECT_EQ(h.run({"cherry-pick", "other"}).exit, kExitNo);
  h.must({"resolve", "part.obj", "--theirs"});
  CliResult c = h.run({"cherry-pick", "--continue"});
  ASSERT_EQ(c.exit, kExitOk) << c.describe();
  EXPECT_TRUE(contains(c.out, "[main ")) << c.out;
  Json top = h.log_json({"-n", "1"}).at(0);
  EXPECT_EQ(top.at("parents").size(), 1u);
  EXPECT_EQ(top.at("parents").at(0).get<std::string>(), head);
  EXPECT_EQ(top.at("author").at("name").get<std::string>(), "Other Artist");
  EXPECT_TRUE(h.status_clean());
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST(CherryPickCli, Refusals) {
  CliHarness h;
  h.init();
  h.copy_shared("meshes/igl_cube.off", "cube.off");
  h.must({"add", "cube.off"});
  h.must({"commit", "-q", "-m", "one"});
  EXPECT_EQ(h.run({"cherry-pick"}).exit, kExitError);
  EXPECT_EQ(h.run({"cherry-pick", "no-such-rev"}).exit, kExitError);
  CliResult cont = h.run({"cherry-pick", "--continue"});
  EXPECT_EQ(cont.exit, kExitError) << cont.describe();
  EXPECT_TRUE(contains(cont.err, "mvcs: error: ")) << cont.describe();
}

}  // namespace
}  // namespace mvcs::test
