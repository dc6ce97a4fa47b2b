// End-to-end: git's everyday habits on boxship snapshots through the real CLI: commit
// --amend, reset in its modes and with paths, mv with history, .mvcsignore, log
// --follow, config.
#include <gtest/gtest.h>

#include <set>

#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

class Habits : public ::testing::Test {
 protected:
  // Commits boxship snapshots 10, 60, 120 to ship.obj as "v1", "v2", "v3".
  void commit_three() {
    h.init();
    int v = 0;
    for (int step : {10, 60, 120}) {
      h.copy_in(boxship(step), "ship.obj");
      h.must({"add", "ship.obj"});
      h.must({"commit", "-q", "-m", "v" + std::to_string(++v)});
    }
    ids = h.commit_ids();
    ASSERT_EQ(ids.size(), 3u);
  }
  void expect_file_is(const std::string& rel, int step) {
    CliResult eq = h.mesh_equal(boxship(step), h.path(rel), true);
    EXPECT_EQ(eq.exit, 0) << rel << " vs snapshot " << step << "\n" << eq.describe();
  }
  void expect_fsck() {
    CliResult r = h.run({"fsck"});
    EXPECT_EQ(r.exit, 0) << r.describe();
  }
  Json head_commit() { return h.log_json({"-n", "1"}).at(0); }

  CliHarness h;
  std::vector<std::string> ids;  // newest first
};

TEST_F(Habits, AmendReplacesTheLastCommitKeepingParentAndAuthor) {
  commit_three();
  // A change staged, then amended in with a new message by someone else.
  h.copy_in(boxship(200), "ship.obj");
  h.must({"add", "ship.obj"});
  CliOptions other;
  other.env = {{"MVCS_AUTHOR_NAME", "Other Artist"}, {"MVCS_AUTHOR_DATE", "@1700001000 +0000"}};
  CliResult r = h.run({"commit", "--amend", "-m", "v3 with more"}, other);
  ASSERT_EQ(r.exit, 0) << r.describe();
  auto now = h.commit_ids();
  ASSERT_EQ(now.size(), 3u);
  EXPECT_NE(now[0], ids[0]);
  EXPECT_EQ(now[1], ids[1]);
  Json c = head_commit();
  EXPECT_EQ(c.at("parents").at(0).get<std::string>(), ids[1]);
  EXPECT_EQ(c.at("message").get<std::string>(), "v3 with more\n");
  EXPECT_EQ(c.at("author").at("name").get<std::string>(), kAuthorName);      // git keeps the author
  EXPECT_EQ(c.at("committer").at("name").get<std::string>(), "Other Artist");
  EXPECT_TRUE(h.status_clean());
  // With --no-edit the message stays; the changes are counted against the parent.
  h.must({"commit", "--amend", "--no-edit", "-q"});
  Json again = h.log_json({"-n", "1", "--stat"}).at(0);
  EXPECT_EQ(again.at("message").get<std::string>(), "v3 with more\n");
  // The amended commit holds snapshot 200.
  h.remove("ship.obj");
  h.must({"checkout", "HEAD", "--", "ship.obj"});
  expect_file_is("ship.obj", 200);
  expect_fsck();
}

TEST_F(Habits, AmendNeedsACommitAndCommitNeedsAMessage) {
  h.init();
  h.copy_in(boxship(10), "ship.obj");
  h.must({"add", "ship.obj"});
  CliResult r = h.run({"commit", "--amend", "-m", "x"});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "nothing to amend")) << r.err;
  // Without -m the editor opens; left as it was (comments only), the commit aborts.
  CliOptions editor;
  editor.env = {{"MVCS_EDITOR", "true"}};
  r = h.run({"commit"}, editor);
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "Aborting commit due to empty commit message.")) << r.err;
  expect_fsck();
}

TEST_F(Habits, ResetSoftMixedHard) {
  commit_three();
  // --soft: the branch moves, v3's content stays staged.
  h.must({"reset", "--soft", "HEAD~1"});
  EXPECT_EQ(h.commit_ids()[0], ids[1]);
  Json s = h.status_json();
  ASSERT_EQ(s.at("staged").size(), 1u);
  EXPECT_EQ(s.at("unstaged").size(), 0u);
  expect_file_is("ship.obj", 120);
  // --mixed (default) back to v1: the index is v1's, the work file still v3's.
  CliResult r = h.must({"reset", ids[2]});
  EXPECT_TRUE(contains(r.out, "Unstaged changes after reset:")) << r.out;
  EXPECT_TRUE(contains(r.out, "M\tship.obj")) << r.out;
  s = h.status_json();
  EXPECT_EQ(s.at("staged").size(), 0u);
  ASSERT_EQ(s.at("unstaged").size(), 1u);
  expect_file_is("ship.obj", 120);
  // --hard to v2: everything is v2's; a file v2 lacks that was tracked goes, untracked stays.
  h.write("notes.txt", "tracked note\n");
  h.must({"add", "notes.txt"});
  h.write("untracked.txt", "keep me\n");
  r = h.must({"reset", "--hard", ids[1]});
  EXPECT_TRUE(contains(r.out, "HEAD is now at " + ids[1].substr(0, 7))) << r.out;
  expect_file_is("ship.obj", 60);
  EXPECT_FALSE(h.exists("notes.txt"));
  EXPECT_TRUE(h.exists("untracked.txt"));
  h.remove("untracked.txt");
  EXPECT_TRUE(h.status_clean());
  // Back to v3 by id: nothing is lost in the store.
  h.must({"reset", "--hard", ids[0]});
  expect_file_is("ship.obj", 120);
  EXPECT_TRUE(h.status_clean());
  expect_fsck();
}

TEST_F(Habits, ResetPathsUnstagesOrTakesTheRevisionsEntry) {
  commit_three();
  h.copy_in(boxship(250), "ship.obj");
  h.must({"add", "ship.obj"});
  h.write("new.txt", "n\n");
  h.must({"add", "new.txt"});
  // `reset -- PATH`: back to HEAD's entry; work file untouched.
  h.must({"reset", "-q", "--", "ship.obj", "new.txt"});
  Json s = h.status_json();
  EXPECT_EQ(s.at("staged").size(), 0u);
  EXPECT_EQ(s.at("unstaged").size(), 1u);
  EXPECT_EQ(s.at("untracked").size(), 1u);
  expect_file_is("ship.obj", 250);
  // `reset PATH` without "--": the same, as in git.
  h.must({"add", "ship.obj"});
  h.must({"reset", "-q", "ship.obj"});
  EXPECT_EQ(h.status_json().at("staged").size(), 0u);
  // `reset REV -- PATH`: the index takes v1's entry; HEAD stays.
  h.must({"reset", "-q", ids[2], "--", "ship.obj"});
  EXPECT_EQ(h.commit_ids()[0], ids[0]);
  h.must({"commit", "-q", "-m", "back to v1"});
  h.remove("ship.obj");
  h.must({"checkout", "HEAD", "--", "ship.obj"});
  expect_file_is("ship.obj", 10);
  // Bad uses fail cleanly.
  EXPECT_EQ(h.run({"reset", "--hard", "HEAD", "--", "ship.obj"}).exit, kExitError);
  EXPECT_EQ(h.run({"reset", "--soft", "--hard"}).exit, kExitError);
  EXPECT_EQ(h.run({"reset", "nosuchrev"}).exit, kExitError);
  expect_fsck();
}

TEST_F(Habits, MvKeepsTheObjectAndLogFollowCrossesTheRename) {
  commit_three();
  CliResult r = h.must({"mv", "-v", "ship.obj", "models/boxship.obj"});
  EXPECT_TRUE(contains(r.out, "Renaming ship.obj to models/boxship.obj")) << r.out;
  EXPECT_FALSE(h.exists("ship.obj"));
  expect_file_is("models/boxship.obj", 120);
  // The staged change is a pure rename: nothing unstaged, the same content.
  Json s = h.status_json();
  EXPECT_EQ(s.at("unstaged").size(), 0u);
  EXPECT_EQ(s.at("untracked").size(), 0u);
  ASSERT_EQ(s.at("staged").size(), 1u);
  EXPECT_EQ(s.at("staged").at(0).at("status").get<std::string>(), "renamed");
  EXPECT_EQ(s.at("staged").at(0).at("from").get<std::string>(), "ship.obj");
  EXPECT_EQ(s.at("staged").at(0).at("path").get<std::string>(), "models/boxship.obj");
  EXPECT_TRUE(contains(h.must({"status"}).out, "renamed:    ship.obj -> models/boxship.obj")) << h.run({"status"}).out;
  CliResult moved = h.must({"commit", "-m", "move"});
  EXPECT_TRUE(contains(moved.out, "ship.obj => models/boxship.obj")) << moved.out;
  // Same content after the move, one more commit.
  h.copy_in(boxship(180), "models/boxship.obj");
  h.must({"commit", "-q", "-a", "-m", "v4"});
  auto plain = split_lines(h.must({"log", "--oneline", "--", "models/boxship.obj"}).out);
  EXPECT_EQ(plain.size(), 2u);
  auto follow = split_lines(h.must({"log", "--oneline", "--follow", "--", "models/boxship.obj"}).out);
  ASSERT_EQ(follow.size(), 5u) << h.run({"log", "--oneline", "--follow", "--", "models/boxship.obj"}).out;
  EXPECT_TRUE(contains(follow.back(), "v1"));
  // mv into an existing directory, and refusals.
  h.write("dir/keep.txt", "k\n");
  h.must({"add", "dir"});
  h.must({"mv", "models/boxship.obj", "dir"});
  EXPECT_TRUE(h.exists("dir/boxship.obj"));
  EXPECT_FALSE(h.exists("models"));  // emptied directories go
  EXPECT_EQ(h.run({"mv", "nope.obj", "x.obj"}).exit, kExitError);
  EXPECT_EQ(h.run({"mv", "dir/boxship.obj", "dir/keep.txt"}).exit, kExitError);
  EXPECT_EQ(h.run({"mv", "dir/boxship.obj", "dir/boxship.ply"}).exit, kExitError);
  expect_fsck();
}

TEST_F(Habits, FollowDetectsARenameWithEditsByFaceIdentity) {
  commit_three();
  // Renamed and edited in one commit (no mv): most faces are shared, so it is a rename.
  h.must({"rm", "-q", "--cached", "ship.obj"});
  h.remove("ship.obj");
  h.copy_in(boxship(125), "hull.obj");
  h.must({"add", "hull.obj"});
  h.must({"commit", "-q", "-m", "renamed and edited"});
  auto follow = split_lines(h.must({"log", "--oneline", "--follow", "--", "hull.obj"}).out);
  EXPECT_EQ(follow.size(), 4u);
  // The diff across the rename is the mesh diff, not a deletion and a new mesh.
  CliResult d = h.run({"diff", "HEAD~1", "HEAD"});
  EXPECT_EQ(d.exit, kExitNo) << d.describe();
  EXPECT_TRUE(contains(d.out, "ship.obj => hull.obj: ")) << d.out;
  EXPECT_TRUE(contains(d.out, "(renamed)")) << d.out;
  EXPECT_FALSE(contains(d.out, "new mesh")) << d.out;
  Json j = Json::parse(h.run({"diff", "--json", "HEAD~1", "HEAD"}).out);
  ASSERT_EQ(j.at("files").size(), 1u) << j.dump();
  EXPECT_EQ(j.at("files").at(0).at("status").get<std::string>(), "renamed");
  EXPECT_EQ(j.at("files").at(0).at("from").get<std::string>(), "ship.obj");
  EXPECT_LT(j.at("files").at(0).at("faces_added").size(), 200u) << "matched across the rename";
  // An unrelated mesh is no rename.
  h.must({"rm", "-q", "hull.obj"});
  h.copy_shared("meshes/c3d_suzanne.obj", "monkey.obj");
  h.must({"add", "monkey.obj"});
  h.must({"commit", "-q", "-m", "other"});
  EXPECT_EQ(split_lines(h.must({"log", "--oneline", "--follow", "--", "monkey.obj"}).out).size(), 1u);
  EXPECT_EQ(h.run({"log", "--follow"}).exit, kExitError);
}

TEST_F(Habits, IgnoreFilesHideUntrackedPathsFromStatusAndAdd) {
  h.init();
  h.write(".mvcsignore", "# renders and caches\n*.png\n/build/\n!keep.png\ncache/\n");
  h.write("parts/.mvcsignore", "*.bak\n!hero.png\n");
  h.copy_in(boxship(10), "ship.obj");
  h.write("a.png", "x");
  h.write("keep.png", "x");
  h.write("build/out.obj", "x");
  h.write("sub/build/kept.txt", "x");  // /build/ is anchored to the root
  h.write("sub/cache/c.txt", "x");
  h.write("parts/x.bak", "x");
  h.write("parts/hero.png", "x");
  h.write("parts/other.png", "x");
  Json s = h.status_json();
  std::set<std::string> untracked;
  for (const auto& p : s.at("untracked")) untracked.insert(p.get<std::string>());
  EXPECT_EQ(untracked, (std::set<std::string>{".mvcsignore", "keep.png", "parts/.mvcsignore", "parts/hero.png",
                                              "ship.obj", "sub/build/kept.txt"}));
  // add -A and add . take the same set.
  h.must({"add", "-A"});
  s = h.status_json();
  EXPECT_EQ(s.at("staged").size(), untracked.size());
  EXPECT_EQ(s.at("untracked").size(), 0u);
  // Naming an ignored file is refused unless -f; a tracked file is never ignored.
  CliResult r = h.run({"add", "a.png"});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "ignored")) << r.err;
  h.must({"add", "-f", "a.png"});
  h.write("a.png", "changed");
  s = h.status_json();
  EXPECT_EQ(s.at("unstaged").size(), 1u);  // tracked now: its changes show
  h.must({"add", "."});
  h.must({"commit", "-q", "-m", "first"});
  h.write("a.png", "changed again");
  s = h.status_json();
  EXPECT_EQ(s.at("unstaged").size(), 1u) << "a tracked file shows changes even when it matches a pattern";
  expect_fsck();
}

TEST_F(Habits, ConfigGetSetListUnsetAndGlobal) {
  h.init();
  h.must({"config", "user.name", "Ada Artist"});
  EXPECT_EQ(h.must({"config", "user.name"}).out, "Ada Artist\n");
  EXPECT_EQ(h.must({"config", "--get", "user.name"}).out, "Ada Artist\n");
  h.must({"config", "--global", "user.email", "ada@example.com"});
  EXPECT_EQ(h.must({"config", "user.email"}).out, "ada@example.com\n");  // falls back to global
  EXPECT_EQ(h.run({"config", "--local", "user.email"}).exit, kExitNo);
  CliResult list = h.must({"config", "--list"});
  EXPECT_TRUE(contains(list.out, "user.name=Ada Artist")) << list.out;
  EXPECT_TRUE(contains(list.out, "user.email=ada@example.com")) << list.out;
  EXPECT_TRUE(contains(h.must({"config", "--global", "--list"}).out, "user.email=ada@example.com"));
  EXPECT_FALSE(contains(h.must({"config", "--global", "--list"}).out, "user.name"));
  h.must({"config", "--unset", "user.name"});
  EXPECT_EQ(h.run({"config", "user.name"}).exit, kExitNo);
  EXPECT_EQ(h.run({"config", "--unset", "user.name"}).exit, kExitNo);
  EXPECT_EQ(h.run({"config", "not-a-key"}).exit, kExitError);
  // The identity comes from config when the environment does not set it.
  h.must({"config", "user.name", "Ada Artist"});
  h.copy_in(boxship(10), "ship.obj");
  h.must({"add", "ship.obj"});
  CliOptions no_env;
  no_env.unset_env = {"MVCS_AUTHOR_NAME", "MVCS_AUTHOR_EMAIL"};
  CliResult c = h.run({"commit", "-q", "-m", "by config"}, no_env);
  ASSERT_EQ(c.exit, 0) << c.describe();
  Json head = head_commit();
  EXPECT_EQ(head.at("author").at("name").get<std::string>(), "Ada Artist");
  EXPECT_EQ(head.at("author").at("email").get<std::string>(), "ada@example.com");
}

}  // namespace
}  // namespace mvcs::test
