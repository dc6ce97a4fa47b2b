// End-to-end: `mvcs log` next to `git log` on the same history (git on a text file, mvcs
// on a mesh): -N, ranges, --author/--grep/--since/--until, --format/--pretty, -p, glob
// pathspecs, remote-tracking decorations, --touching in the formats, --stat's note.
#include <gtest/gtest.h>

#include "tests/commands/GitTwin.h"

namespace mvcs::test {
namespace {

constexpr int64_t kT0 = 1700000000;

class GitLog : public ::testing::Test {
 protected:
  // first (Test User), second (Other Artist, +500 s), third adds pic.png (+1000 s);
  // branch "side" at second.
  void SetUp() override {
    t.commit(0, "first", kT0);
    t.commit(1, "second: moved", kT0 + 500, "Other Artist");
    t.write_both("pic.png", std::string("\x89PNG\r\n\x1a\n\0\0\0\x0dIHDR", 16));
    ASSERT_EQ(t.git({"add", "pic.png"}).exit, 0);
    ASSERT_EQ(t.git({"commit", "-q", "-m", "third: texture"}, {}, kT0 + 1000).exit, 0);
    ASSERT_EQ(t.mvcs({"add", "pic.png"}).exit, 0);
    ASSERT_EQ(t.mvcs({"commit", "-q", "-m", "third: texture"}, {}, kT0 + 1000).exit, 0);
    ASSERT_EQ(t.git({"branch", "side", "HEAD~1"}).exit, 0);
    ASSERT_EQ(t.mvcs({"branch", "side", "HEAD~1"}).exit, 0);
  }
  GitTwin t;
};

TEST_F(GitLog, CountsAndRanges) {
  t.expect_same({"log", "-2", "--oneline", "--decorate"});
  t.expect_same({"log", "-1", "--format=%s"});
  t.expect_same({"log", "--oneline", "--decorate", "side..main"});
  t.expect_same({"log", "--oneline", "--decorate", "main..side"});  // nothing
  t.expect_same({"log", "--oneline", "--decorate", "main...side"});
  t.expect_same({"log", "--format=%s", "HEAD~2..HEAD"});
  t.expect_same({"log", "--format=%s", "..side"});  // HEAD..side
  t.expect_same({"log", "--format=%s", "^side", "main"});
  EXPECT_EQ(split_lines(t.mvcs({"log", "-1"}).out).size(), 5u);  // commit, Author, Date, blank, message
  // A side that names nothing: an error in both, the usual exit codes.
  auto [g, m] = t.both({"log", "nosuch..main"});
  EXPECT_EQ(g.exit, 128);
  EXPECT_EQ(m.exit, kExitError) << m.describe();
  EXPECT_TRUE(contains(m.err, "nosuch")) << m.err;
}

TEST_F(GitLog, AuthorGrepAndDates) {
  t.expect_same({"log", "--format=%an %s", "--author=Other"});
  t.expect_same({"log", "--format=%an %s", "--author=^Test"});
  t.expect_same({"log", "--format=%s", "--grep=texture"});
  t.expect_same({"log", "--format=%s", "-i", "--grep=TEXTURE"});
  t.expect_same({"log", "--format=%s", "--grep=nothing like it"});
  t.expect_same({"log", "--format=%s", "--since=@" + std::to_string(kT0 + 400)});
  t.expect_same({"log", "--format=%s", "--until=@" + std::to_string(kT0 + 600)});
  t.expect_same({"log", "--format=%s", "--after=@" + std::to_string(kT0 + 400), "--before=@" + std::to_string(kT0 + 600)});
  t.expect_same({"log", "--format=%s", "--since=2 weeks ago"});  // 2023: nothing
  t.expect_same({"log", "--format=%s", "--since=2023-11-01"});
  // git reads a date it cannot make out as "now" and shows nothing; mvcs says so.
  CliResult m = t.mvcs({"log", "--since=someday soon"});
  EXPECT_EQ(m.exit, kExitError) << m.describe();
  EXPECT_TRUE(contains(m.err, "someday soon")) << m.err;
  EXPECT_EQ(t.mvcs({"log", "--grep=["}).exit, kExitError);
}

TEST_F(GitLog, FormatPlaceholdersAndPrettyStyles) {
  t.expect_same({"log", "--format=%H|%h|%an|%ae|%ad|%ar|%at|%s|%d|%p|%cn|%%|%x"});
  t.expect_same({"log", "--pretty=format:%h %s"});  // separators: no newline after the last
  EXPECT_NE(t.mvcs({"log", "--pretty=format:%h"}).out.back(), '\n');
  t.expect_same({"log", "--pretty=tformat:%h%n%an"});
  t.expect_same({"log", "--pretty=oneline", "--decorate"});
  t.expect_same({"log", "--pretty=short", "--decorate"});
  t.expect_same({"log", "--pretty=medium", "-1", "--decorate"});
  t.expect_same({"log", "--format=%s", "--graph"});
  auto [g, m] = t.both({"log", "--pretty=nosuchstyle"});
  EXPECT_EQ(g.exit, 128);
  EXPECT_EQ(m.exit, kExitError);
}

TEST_F(GitLog, PatchShowsEachCommitsChanges) {
  auto [g, m] = t.both({"log", "-p", "--format=%s"});
  ASSERT_EQ(m.exit, 0) << m.describe();
  EXPECT_EQ(g.exit, 0);
  // The same commits, each followed by a blank line and one block per changed path.
  auto heads = [](const std::string& out) {
    std::vector<std::string> v;
    for (const auto& l : split_lines(out)) {
      if (l.rfind("diff ", 0) == 0) v.push_back("diff" + shape(l.substr(l.find(" a/"))));
      else if (l == "first" || l == "second: moved" || l == "third: texture") v.push_back(l);
    }
    return v;
  };
  EXPECT_EQ(heads(m.out), heads(g.out)) << g.out << "\n----\n" << m.out;
  // The blob: git's line exactly; the meshes: their diff summaries.
  EXPECT_TRUE(contains(g.out, "Binary files /dev/null and b/pic.png differ\n")) << g.out;
  EXPECT_TRUE(contains(m.out, "Binary files /dev/null and b/pic.png differ\n")) << m.out;
  EXPECT_TRUE(contains(m.out, "shape.obj: +0 faces, -0 faces, 1 vertex moved")) << m.out;
  EXPECT_TRUE(contains(m.out, "(new mesh)")) << m.out;
  // Medium form: message, blank line, the blocks.
  CliResult one = t.mvcs({"log", "-1", "-p", "HEAD~1"});
  auto lines = split_lines(one.out);
  ASSERT_GE(lines.size(), 8u) << one.out;
  EXPECT_EQ(lines[4], "    second: moved");
  EXPECT_EQ(lines[5], "");
  EXPECT_EQ(lines[6], "diff --mvcs a/shape.obj b/shape.obj");
}

TEST_F(GitLog, GlobPathspecs) {
  t.expect_same({"log", "--format=%s", "--", "*.png"});
  t.expect_same({"log", "--format=%s", "--", "pic.*"});
  t.expect_same({"log", "--format=%s", "--", "*.nothing"});
  // A glob reaches into directories, as git's does.
  t.write_both("textures/wood.png", std::string("\x89PNG\0wood", 9));
  ASSERT_EQ(t.git({"add", "textures"}).exit, 0);
  ASSERT_EQ(t.git({"commit", "-q", "-m", "wood"}).exit, 0);
  ASSERT_EQ(t.mvcs({"add", "textures"}).exit, 0);
  ASSERT_EQ(t.mvcs({"commit", "-q", "-m", "wood"}).exit, 0);
  t.expect_same({"log", "--format=%s", "--", "*.png"});
  t.expect_same({"log", "--format=%s", "--", "textures/*"});
}

TEST_F(GitLog, RemoteTrackingBranchesDecorate) {
  // Clones of each: their main and origin/main both on the newest commit.
  CliResult g = t.g.run_program({kGit, "clone", "-q", t.g.work().string(), t.g.root().string() + "/clone"});
  ASSERT_EQ(g.exit, 0) << g.describe();
  CliResult m = t.m.run({"clone", "-q", t.m.work().string(), "../clone"});
  ASSERT_EQ(m.exit, 0) << m.describe();
  CliOptions in_clone;
  in_clone.cwd = "../clone";
  g = t.git({"-C", t.g.root().string() + "/clone", "log", "--format=%s%d", "-1"});
  m = t.mvcs({"log", "--format=%s%d", "-1"}, in_clone);
  EXPECT_EQ(g.out, "third: texture (HEAD -> main, origin/main, origin/HEAD)\n");
  EXPECT_EQ(m.out, "third: texture (HEAD -> main, origin/main)\n") << m.describe();
  m = t.mvcs({"log", "--oneline", "origin/side"}, in_clone);
  EXPECT_TRUE(contains(m.out, "(origin/side) second: moved")) << m.out;
}

TEST_F(GitLog, StatNoteOnceAndTouchingInTheFormats) {
  CliResult m = t.mvcs({"log", "--stat"});
  ASSERT_EQ(m.exit, 0) << m.describe();
  size_t notes = 0;
  for (size_t at = 0; (at = m.out.find("faces counted by exact identity", at)) != std::string::npos; ++at) ++notes;
  EXPECT_EQ(notes, 1u) << m.out;
  EXPECT_TRUE(contains(m.out.substr(m.out.rfind("shape.obj |")), "faces counted by exact identity")) << "the note comes last";
  // git's shape: the blocks in the same places.
  CliResult g = t.git({"log", "--stat", "--format=%s"});
  m = t.mvcs({"log", "--stat", "--format=%s"});
  auto g_lines = split_lines(g.out), m_lines = split_lines(m.out);
  ASSERT_EQ(m_lines.size(), g_lines.size() + 2) << g.out << "\n----\n" << m.out;  // + blank, note
  for (size_t i = 0; i < g_lines.size(); ++i) {
    EXPECT_EQ(m_lines[i].empty(), g_lines[i].empty()) << i;
    EXPECT_EQ(m_lines[i].rfind(" 1 file changed", 0) == 0, g_lines[i].rfind(" 1 file changed", 0) == 0) << i;
  }
  // --touching (mvcs only): a subset of the log, in whichever format was asked for. The
  // vertex the second commit moved sits at (1.5, 0.25, -1) after it.
  CliResult all = t.mvcs({"log", "--format=%h %s", "--", "shape.obj"});
  CliResult near = t.mvcs({"log", "--format=%h %s", "--touching", "1.5,0.25,-1:0.01", "--", "shape.obj"});
  ASSERT_EQ(near.exit, 0) << near.describe();
  auto near_lines = split_lines(near.out);
  ASSERT_EQ(near_lines.size(), 1u) << near.out << "\nof\n" << all.out;
  EXPECT_EQ(near_lines[0], split_lines(all.out).at(0));
  CliResult medium = t.mvcs({"log", "--touching", "1.5,0.25,-1:0.01", "--", "shape.obj"});
  EXPECT_EQ(split_lines(medium.out).at(0).rfind("commit ", 0), 0u) << medium.out;
}

}  // namespace
}  // namespace mvcs::test
