// End-to-end branches, switching, detached HEAD and tags through the real CLI, checked
// against git's behaviour.
#include <gtest/gtest.h>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

fs::path prusa(int v) {
  char name[16];
  std::snprintf(name, sizeof name, "%04d.obj", v);
  return shared_data("histories/prusa-i3_x-carriage") / name;
}

// main: "one" (a.obj = v1, notes.txt), then feat: "two" (a.obj = v2, only-feat.off).
class BranchTest : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    h.copy_in(prusa(1), "a.obj");
    h.write("notes.txt", "shared notes\n");
    ASSERT_EQ(h.run({"add", "a.obj", "notes.txt"}).exit, 0);
    ASSERT_EQ(h.run({"commit", "-q", "-m", "one"}).exit, 0);
    one = h.commit_ids().front();
  }

  // Makes branch feat with a second commit and goes back to main.
  void make_feat() {
    CliResult sw = h.run({"switch", "-c", "feat"});
    ASSERT_EQ(sw.exit, 0) << sw.describe();
    h.copy_in(prusa(2), "a.obj");
    h.copy_shared("meshes/igl_cube.off", "only-feat.off");
    ASSERT_EQ(h.run({"add", "."}).exit, 0);
    ASSERT_EQ(h.run({"commit", "-q", "-m", "two"}).exit, 0);
    two = h.commit_ids().front();
    CliResult back = h.run({"switch", "main"});
    ASSERT_EQ(back.exit, 0) << back.describe();
  }

  std::vector<std::string> branch_list() { return split_lines(h.must({"branch"}).out); }
  std::string head_branch() {
    Json s = h.status_json();
    return s.is_object() && s.at("branch").is_string() ? s.at("branch").get<std::string>() : "";
  }
  std::string head_id() {
    Json s = h.status_json();
    return s.is_object() && s.at("head").is_string() ? s.at("head").get<std::string>() : "";
  }

  CliHarness h;
  std::string one, two;
};

TEST_F(BranchTest, CreateListDelete) {
  EXPECT_EQ(branch_list(), (std::vector<std::string>{"* main"}));
  CliResult c = h.run({"branch", "feat"});
  EXPECT_EQ(c.exit, 0) << c.describe();
  EXPECT_EQ(branch_list(), (std::vector<std::string>{"  feat", "* main"}));
  EXPECT_EQ(head_branch(), "main") << "creating a branch must not switch to it";
  EXPECT_EQ(h.commit_ids("feat"), h.commit_ids("main"));

  CliResult dup = h.run({"branch", "feat"});
  EXPECT_EQ(dup.exit, kExitError) << dup.describe();
  EXPECT_TRUE(contains(dup.err, "feat")) << dup.describe();
  for (const char* bad : {"bad..name", "a b", "ends.lock", "HEAD~1", "x:y", "HEAD"}) {
    CliResult b = h.run({"branch", bad});
    EXPECT_EQ(b.exit, kExitError) << "invalid branch name accepted: " << bad << "\n" << b.describe();
  }
  EXPECT_EQ(branch_list(), (std::vector<std::string>{"  feat", "* main"}));

  // A start point.
  ASSERT_EQ(h.run({"commit", "-q", "--allow-empty", "-m", "empty"}).exit, 0);
  EXPECT_EQ(h.run({"branch", "old", "HEAD~1"}).exit, 0);
  EXPECT_EQ(h.commit_ids("old").front(), one);
  EXPECT_EQ(h.run({"branch", "nowhere", "nosuchrev"}).exit, kExitError);

  // -d of a branch merged into HEAD (feat and old are ancestors of main).
  CliResult d = h.run({"branch", "-d", "feat"});
  EXPECT_EQ(d.exit, 0) << d.describe();
  EXPECT_TRUE(contains(d.out, "Deleted branch feat")) << d.describe();
  EXPECT_EQ(h.run({"branch", "-d", "old"}).exit, 0);
  EXPECT_EQ(branch_list(), (std::vector<std::string>{"* main"}));
  CliResult missing = h.run({"branch", "-d", "feat"});
  EXPECT_EQ(missing.exit, kExitError) << missing.describe();
  EXPECT_TRUE(contains(missing.err, "feat"));
}

TEST_F(BranchTest, DeleteRefusesUnmergedUnlessForced) {
  make_feat();
  CliResult d = h.run({"branch", "-d", "feat"});
  EXPECT_EQ(d.exit, kExitError) << d.describe();
  EXPECT_TRUE(contains(d.err, "not fully merged")) << d.describe();
  EXPECT_EQ(branch_list(), (std::vector<std::string>{"  feat", "* main"}));
  EXPECT_EQ(h.commit_ids("feat").front(), two);

  CliResult f = h.run({"branch", "-D", "feat"});
  EXPECT_EQ(f.exit, 0) << f.describe();
  EXPECT_TRUE(contains(f.out, two.substr(0, 7))) << "git names the commit the branch was at\n" << f.describe();
  EXPECT_EQ(branch_list(), (std::vector<std::string>{"* main"}));
  EXPECT_EQ(h.run({"log", "-n", "1", "feat"}).exit, kExitError);
  // The commit itself is still there (unreachable, until gc).
  EXPECT_EQ(h.run({"show", "-q", two}).exit, 0);
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST_F(BranchTest, DeleteRefusesCurrentBranch) {
  for (const char* flag : {"-d", "-D"}) {
    CliResult r = h.run({"branch", flag, "main"});
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, "main")) << r.describe();
  }
  EXPECT_EQ(branch_list(), (std::vector<std::string>{"* main"}));
  EXPECT_EQ(head_branch(), "main");
  EXPECT_EQ(head_id(), one);
}

TEST_F(BranchTest, SwitchCreate) {
  CliResult r = h.run({"switch", "-c", "feat"});
  EXPECT_EQ(r.exit, 0) << r.describe();
  EXPECT_TRUE(contains(r.err + r.out, "Switched to a new branch 'feat'")) << r.describe();
  EXPECT_EQ(head_branch(), "feat");
  EXPECT_EQ(head_id(), one);
  EXPECT_EQ(branch_list(), (std::vector<std::string>{"* feat", "  main"}));
  std::string why;
  EXPECT_TRUE(h.status_clean(&why)) << why;

  CliResult dup = h.run({"switch", "-c", "main"});
  EXPECT_EQ(dup.exit, kExitError) << dup.describe();
  EXPECT_EQ(head_branch(), "feat");

  // Commits go to the new branch only.
  ASSERT_EQ(h.run({"commit", "-q", "--allow-empty", "-m", "on feat"}).exit, 0);
  EXPECT_EQ(h.commit_ids("feat").size(), 2u);
  EXPECT_EQ(h.commit_ids("main").size(), 1u);

  // -c with a start point, and checkout -b.
  CliResult s2 = h.run({"switch", "-c", "from-main", "main"});
  EXPECT_EQ(s2.exit, 0) << s2.describe();
  EXPECT_EQ(head_id(), one);
  CliResult b = h.run({"checkout", "-b", "via-checkout"});
  EXPECT_EQ(b.exit, 0) << b.describe();
  EXPECT_EQ(head_branch(), "via-checkout");
  CliResult none = h.run({"switch", "nosuchbranch"});
  EXPECT_EQ(none.exit, kExitError) << none.describe();
  EXPECT_EQ(head_branch(), "via-checkout");
}

TEST_F(BranchTest, SwitchUpdatesTheWorkTree) {
  make_feat();
  EXPECT_FALSE(h.exists("only-feat.off")) << "switching back to main must remove feat's file";
  EXPECT_EQ(h.mesh_equal(prusa(1), h.path("a.obj")).exit, 0);
  CliResult r = h.run({"switch", "feat"});
  ASSERT_EQ(r.exit, 0) << r.describe();
  EXPECT_TRUE(contains(r.err + r.out, "Switched to branch 'feat'")) << r.describe();
  EXPECT_TRUE(h.exists("only-feat.off"));
  EXPECT_EQ(h.mesh_equal(prusa(2), h.path("a.obj")).exit, 0);
  EXPECT_EQ(h.mesh_equal(shared_data("meshes/igl_cube.off"), h.path("only-feat.off")).exit, 0);
  std::string why;
  EXPECT_TRUE(h.status_clean(&why)) << why;
  EXPECT_EQ(head_id(), two);
  // Switching to the current branch is a no-op.
  EXPECT_EQ(h.run({"switch", "feat"}).exit, 0);
  EXPECT_TRUE(h.status_clean(&why)) << why;
}

TEST_F(BranchTest, SwitchRefusesToOverwriteUncommittedChanges) {
  make_feat();
  // An unstaged change to a file the switch must change.
  h.copy_in(prusa(3), "a.obj");
  const std::string local = h.read("a.obj");
  Json before = h.status_json();
  CliResult r = h.run({"switch", "feat"});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "a.obj")) << "the message must list the file\n" << r.describe();
  EXPECT_FALSE(contains(r.err, "notes.txt")) << "only files in the way are listed\n" << r.describe();
  EXPECT_TRUE(h.read("a.obj") == local) << "the local change was overwritten";
  EXPECT_FALSE(h.exists("only-feat.off")) << "a refused switch must write nothing";
  EXPECT_EQ(head_branch(), "main");
  EXPECT_EQ(head_id(), one);
  EXPECT_EQ(h.run({"status", "--json"}).out, h.run({"status", "--json"}).out);
  EXPECT_EQ(h.status_json().at("unstaged").size(), before.at("unstaged").size());

  // The same change staged.
  ASSERT_EQ(h.run({"add", "a.obj"}).exit, 0);
  CliResult staged = h.run({"switch", "feat"});
  EXPECT_EQ(staged.exit, kExitError) << staged.describe();
  EXPECT_TRUE(contains(staged.err, "a.obj")) << staged.describe();
  EXPECT_TRUE(h.read("a.obj") == local);
  EXPECT_EQ(head_branch(), "main");
  EXPECT_EQ(h.status_json().at("staged").size(), 1u) << "the staged change must survive";

  // checkout BRANCH refuses the same way.
  CliResult co = h.run({"checkout", "feat"});
  EXPECT_EQ(co.exit, kExitError) << co.describe();
  EXPECT_TRUE(h.read("a.obj") == local);
  EXPECT_EQ(head_branch(), "main");
}

TEST_F(BranchTest, SwitchRefusesToOverwriteUntrackedFile) {
  make_feat();
  // feat tracks only-feat.off; an untracked file of that name here is in the way.
  h.write("only-feat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  const std::string local = h.read("only-feat.off");
  CliResult r = h.run({"switch", "feat"});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "only-feat.off")) << r.describe();
  EXPECT_TRUE(h.read("only-feat.off") == local) << "the untracked file was overwritten";
  EXPECT_EQ(head_branch(), "main");
  EXPECT_EQ(h.mesh_equal(prusa(1), h.path("a.obj")).exit, 0) << "a refused switch must write nothing";
}

TEST_F(BranchTest, SwitchCarriesUnrelatedLocalChanges) {
  make_feat();
  h.write("notes.txt", "edited locally\n");          // tracked, same on both branches
  h.write("scratch.txt", "untracked\n");              // untracked
  h.copy_shared("meshes/igl_2triangles.off", "staged-new.off");
  ASSERT_EQ(h.run({"add", "staged-new.off"}).exit, 0);  // a staged new file
  CliResult r = h.run({"switch", "feat"});
  ASSERT_EQ(r.exit, 0) << r.describe();
  EXPECT_EQ(head_branch(), "feat");
  EXPECT_EQ(h.read("notes.txt"), "edited locally\n");
  EXPECT_EQ(h.read("scratch.txt"), "untracked\n");
  EXPECT_TRUE(h.exists("staged-new.off"));
  EXPECT_EQ(h.mesh_equal(prusa(2), h.path("a.obj")).exit, 0);
  Json s = h.status_json();
  ASSERT_EQ(s.at("unstaged").size(), 1u) << h.run({"status", "--json"}).out;
  EXPECT_EQ(s.at("unstaged").at(0).at("path").get<std::string>(), "notes.txt");
  ASSERT_EQ(s.at("staged").size(), 1u) << h.run({"status", "--json"}).out;
  EXPECT_EQ(s.at("staged").at(0).at("path").get<std::string>(), "staged-new.off");
  EXPECT_EQ(s.at("staged").at(0).at("status").get<std::string>(), "added");
  ASSERT_EQ(s.at("untracked").size(), 1u);
  EXPECT_EQ(s.at("untracked").at(0).get<std::string>(), "scratch.txt");
  // And back again.
  ASSERT_EQ(h.run({"switch", "main"}).exit, 0);
  EXPECT_EQ(h.read("notes.txt"), "edited locally\n");
  EXPECT_EQ(h.status_json().at("staged").size(), 1u);
}

TEST_F(BranchTest, CheckoutCommitDetachesHead) {
  make_feat();
  CliResult r = h.run({"checkout", two});
  ASSERT_EQ(r.exit, 0) << r.describe();
  EXPECT_TRUE(contains(r.err + r.out, "detached")) << r.describe();
  CliResult st = h.must({"status"});
  EXPECT_TRUE(contains(st.out, "HEAD detached at")) << st.out;
  EXPECT_TRUE(contains(st.out, two.substr(0, 7))) << st.out;
  Json s = h.status_json();
  EXPECT_TRUE(s.at("branch").is_null()) << "status --json branch must be null when detached";
  EXPECT_EQ(s.at("head").get<std::string>(), two);
  EXPECT_EQ(h.mesh_equal(prusa(2), h.path("a.obj")).exit, 0);
  EXPECT_TRUE(h.exists("only-feat.off"));

  // A commit on a detached HEAD moves HEAD only.
  CliResult c = h.run({"commit", "--allow-empty", "-m", "detached work"});
  ASSERT_EQ(c.exit, 0) << c.describe();
  EXPECT_TRUE(contains(c.out, "detached HEAD")) << c.describe();
  std::string detached = head_id();
  EXPECT_NE(detached, two);
  EXPECT_EQ(h.commit_ids("feat").front(), two);
  EXPECT_EQ(h.commit_ids("main").front(), one);

  // checkout of a branch re-attaches.
  ASSERT_EQ(h.run({"checkout", "main"}).exit, 0);
  EXPECT_EQ(head_branch(), "main");
  EXPECT_FALSE(h.exists("only-feat.off"));
  // switch --detach with a revision; checkout of a tag detaches too.
  ASSERT_EQ(h.run({"switch", "--detach", "feat~1"}).exit, 0);
  EXPECT_TRUE(h.status_json().at("branch").is_null());
  EXPECT_EQ(head_id(), one);
  ASSERT_EQ(h.run({"tag", "t-two", two}).exit, 0);
  ASSERT_EQ(h.run({"checkout", "t-two"}).exit, 0);
  EXPECT_TRUE(h.status_json().at("branch").is_null());
  EXPECT_EQ(head_id(), two);
  // Plain `switch` to a non-branch revision is refused, like git.
  CliResult sw = h.run({"switch", one});
  EXPECT_EQ(sw.exit, kExitError) << sw.describe();
  EXPECT_EQ(head_id(), two);
  EXPECT_EQ(h.run({"switch", "main"}).exit, 0);
  EXPECT_EQ(head_branch(), "main");
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

// git: `git branch` on a detached HEAD lists "* (HEAD detached at <short id>)" first.
TEST_F(BranchTest, BranchListMarksADetachedHead) {
  make_feat();
  ASSERT_EQ(h.run({"checkout", "-q", one}).exit, 0);
  auto lines = branch_list();
  ASSERT_FALSE(lines.empty());
  EXPECT_TRUE(lines[0].rfind("* (HEAD detached at ", 0) == 0) << h.run({"branch"}).out;
  EXPECT_TRUE(contains(lines[0], one.substr(0, 7))) << lines[0];
  EXPECT_TRUE(std::find(lines.begin(), lines.end(), "  main") != lines.end()) << "main must not be current";
  EXPECT_TRUE(std::find(lines.begin(), lines.end(), "  feat") != lines.end());
  size_t starred = 0;
  for (const auto& l : lines) starred += l.rfind("* ", 0) == 0;
  EXPECT_EQ(starred, 1u);
}

TEST_F(BranchTest, LightweightAndAnnotatedTags) {
  make_feat();
  EXPECT_EQ(h.must({"tag"}).out, "");
  CliResult lw = h.run({"tag", "v1"});
  EXPECT_EQ(lw.exit, 0) << lw.describe();
  CliResult an = h.run({"tag", "-m", "Release two", "v2", "feat"});
  EXPECT_EQ(an.exit, 0) << an.describe();
  EXPECT_EQ(split_lines(h.must({"tag"}).out), (std::vector<std::string>{"v1", "v2"}));

  // A lightweight tag names the commit; an annotated one is a tag object.
  EXPECT_EQ(h.must({"cat-object", "-t", "v1"}).out, "commit\n");
  EXPECT_EQ(h.must({"cat-object", "-t", "v2"}).out, "tag\n");
  Json tag = h.json_of({"cat-object", "--json", "v2"});
  ASSERT_TRUE(tag.is_object());
  EXPECT_EQ(tag.at("type").get<std::string>(), "tag");
  EXPECT_EQ(tag.at("object").get<std::string>(), two);
  EXPECT_EQ(tag.at("name").get<std::string>(), "v2");
  EXPECT_TRUE(contains(tag.at("message").get<std::string>(), "Release two"));
  EXPECT_EQ(tag.at("tagger").get<std::string>(), kAuthorName);
  // Both resolve as revisions (the annotated tag peels to its commit).
  EXPECT_EQ(h.commit_ids("v1").front(), one);
  EXPECT_EQ(h.commit_ids("v2").front(), two);
  EXPECT_EQ(h.commit_ids("v2~1").front(), one);
  CliResult log = h.must({"log", "--oneline", "feat"});
  EXPECT_TRUE(contains(log.out, "tag: v2")) << log.out;
  EXPECT_TRUE(contains(log.out, "tag: v1")) << log.out;

  CliResult dup = h.run({"tag", "v1"});
  EXPECT_EQ(dup.exit, kExitError) << dup.describe();
  EXPECT_EQ(h.run({"tag", "bad..tag"}).exit, kExitError);
  EXPECT_EQ(h.run({"tag", "v9", "nosuchrev"}).exit, kExitError);

  CliResult d = h.run({"tag", "-d", "v1"});
  EXPECT_EQ(d.exit, 0) << d.describe();
  EXPECT_TRUE(contains(d.out, "Deleted tag 'v1'")) << d.describe();
  EXPECT_EQ(split_lines(h.must({"tag"}).out), (std::vector<std::string>{"v2"}));
  EXPECT_EQ(h.run({"log", "-n", "1", "v1"}).exit, kExitError);
  CliResult again = h.run({"tag", "-d", "v1"});
  EXPECT_EQ(again.exit, kExitError) << again.describe();
  EXPECT_EQ(h.run({"tag", "-d", "v2"}).exit, 0);
  EXPECT_EQ(h.must({"tag"}).out, "");
  // Deleting tags never touches branches or commits.
  EXPECT_EQ(h.commit_ids("feat").front(), two);
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

// Red team (issue 14, item 11): a file in one branch where the other has a directory
// made the switch fail halfway (it wrote the file over the directory, or the reverse);
// now removals go first, and a directory holding anything else stops the switch before
// it writes anything.
TEST_F(BranchTest, SwitchBetweenAFileAndADirectoryOfTheSameName) {
  h.write("parts", "a file named parts\n");
  h.must({"add", "parts"});
  h.must({"commit", "-q", "-m", "parts as a file"});
  h.must({"switch", "-q", "-c", "feat"});
  h.must({"rm", "-q", "parts"});
  h.copy_in(prusa(2), "a.obj");
  h.copy_in(prusa(3), "parts/wheel.obj");
  h.must({"add", "."});
  h.must({"commit", "-q", "-m", "parts as a directory"});
  CliResult back = h.run({"switch", "main"});
  ASSERT_EQ(back.exit, 0) << back.describe();
  EXPECT_EQ(h.read("parts"), "a file named parts\n");
  EXPECT_EQ(h.mesh_equal(prusa(1), h.path("a.obj")).exit, 0);
  std::string why;
  EXPECT_TRUE(h.status_clean(&why)) << why;
  h.must({"switch", "feat"});
  EXPECT_EQ(h.mesh_equal(prusa(3), h.path("parts/wheel.obj")).exit, 0);
  EXPECT_TRUE(h.status_clean(&why)) << why;

  // An untracked file in the directory: refused, and nothing written.
  h.write("parts/extra.txt", "mine\n");
  CliResult r = h.run({"switch", "main"});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "parts (a directory where the target has a file)")) << r.describe();
  EXPECT_EQ(h.mesh_equal(prusa(2), h.path("a.obj")).exit, 0) << "a refused switch wrote a.obj";
  EXPECT_EQ(h.read("parts/extra.txt"), "mine\n");
  EXPECT_EQ(head_branch(), "feat");
  h.remove("parts/extra.txt");
  // An untracked file where the target has a directory.
  h.must({"switch", "main"});
  h.must({"rm", "-q", "--cached", "parts"});
  h.must({"commit", "-q", "-m", "parts untracked"});
  CliResult f = h.run({"switch", "feat"});
  EXPECT_EQ(f.exit, kExitError) << f.describe();
  EXPECT_TRUE(contains(f.err, "parts (a file where the target has a directory)")) << f.describe();
  EXPECT_EQ(h.read("parts"), "a file named parts\n");
}

// A switch killed halfway (strace delivers SIGKILL at the fsync of the third file it
// writes: two files are in place, the third's temporary is on disk) is finished by
// running it again, which leaves no temporary behind. The re-run used to refuse: the
// files already written looked like local changes.
TEST_F(BranchTest, ARerunFinishesAKilledSwitchAndLeavesNoTemporaries) {
  h.must({"switch", "-q", "-c", "feat"});
  for (int i = 0; i < 6; ++i) h.copy_in(prusa(2 + i), "part" + std::to_string(i) + ".obj");
  h.must({"add", "."});
  h.must({"commit", "-q", "-m", "six parts"});
  h.must({"switch", "-q", "main"});
  // Killed as the third work file is renamed into place (strace counts calls per thread,
  // and the renames are the main thread's; each file's fsync is its writer's thread's).
  CliResult killed = h.run_program(
      {"/usr/bin/strace", "-f", "-qq", "-o", "/dev/null", "-e", "inject=rename:signal=KILL:when=3", MVCS_BINARY, "switch", "feat"});
  EXPECT_NE(killed.exit, 0) << killed.describe();
  EXPECT_EQ(head_branch(), "main");
  auto temporaries = [&] {
    int n = 0;
    for (const auto& e : fs::directory_iterator(h.work()))
      n += contains(e.path().filename().string(), ".mvcs-tmp-");
    return n;
  };
  EXPECT_EQ(temporaries(), 1) << "the kill came elsewhere than meant";
  EXPECT_TRUE(h.exists("part0.obj") && h.exists("part1.obj") && !h.exists("part5.obj"));
  CliResult again = h.run({"switch", "feat"});
  ASSERT_EQ(again.exit, 0) << again.describe();
  EXPECT_EQ(head_branch(), "feat");
  EXPECT_EQ(temporaries(), 0);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(h.mesh_equal(prusa(2 + i), h.path("part" + std::to_string(i) + ".obj")).exit, 0);
  std::string why;
  EXPECT_TRUE(h.status_clean(&why)) << why;
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

}  // namespace
}  // namespace mvcs::test
