// .mvcsignore patterns against gitignore(5)'s documented examples, and against
// `git check-ignore` itself over a tree of awkward names.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "vcs/worktree/IgnoreRules.h"

namespace mvcs::vcs {
namespace {

IgnoreRules rules(const std::string& text, const std::string& base = "") {
  IgnoreRules r;
  r.add_file(base, text);
  return r;
}

TEST(Wildmatch, StarsQuestionMarksAndClasses) {
  EXPECT_TRUE(wildmatch("*.obj", "ship.obj"));
  EXPECT_FALSE(wildmatch("*.obj", "dir/ship.obj"));  // * stops at /
  EXPECT_TRUE(wildmatch("a?c", "abc"));
  EXPECT_FALSE(wildmatch("a?c", "a/c"));
  EXPECT_TRUE(wildmatch("v[0-9].obj", "v7.obj"));
  EXPECT_FALSE(wildmatch("v[!0-9].obj", "v7.obj"));
  EXPECT_TRUE(wildmatch("v[^0-9].obj", "vx.obj"));
  EXPECT_TRUE(wildmatch("\\*lit", "*lit"));
  EXPECT_FALSE(wildmatch("\\*lit", "xlit"));
  EXPECT_TRUE(wildmatch("**/foo", "foo"));
  EXPECT_TRUE(wildmatch("**/foo", "a/b/foo"));
  EXPECT_TRUE(wildmatch("a/**/b", "a/b"));
  EXPECT_TRUE(wildmatch("a/**/b", "a/x/y/b"));
  EXPECT_FALSE(wildmatch("a/**/b", "a/x/y/c"));
  EXPECT_TRUE(wildmatch("abc/**", "abc/x/y"));
  EXPECT_FALSE(wildmatch("abc/**", "abc"));
}

// The examples of gitignore(5), "PATTERN FORMAT" and "EXAMPLES".
TEST(IgnoreRules, GitDocumentedExamples) {
  // "The pattern hello.* matches any file or directory whose name begins with hello."
  auto r = rules("hello.*\n");
  EXPECT_TRUE(r.ignored("hello.txt"));
  EXPECT_TRUE(r.ignored("a/b/hello.obj"));
  // "doc/frotz/ and /doc/frotz/ have the same effect"; "frotz/ matches frotz and a/frotz".
  for (const char* p : {"doc/frotz/\n", "/doc/frotz/\n"}) {
    auto d = rules(p);
    EXPECT_TRUE(d.ignored("doc/frotz", true)) << p;
    EXPECT_TRUE(d.ignored("doc/frotz/x.obj")) << p;
    EXPECT_FALSE(d.ignored("a/doc/frotz/x.obj")) << p;
    EXPECT_FALSE(d.ignored("doc/frotz")) << p;  // a file named frotz: dir-only pattern
  }
  auto f = rules("frotz/\n");
  EXPECT_TRUE(f.ignored("frotz/x"));
  EXPECT_TRUE(f.ignored("a/frotz/x"));
  // "/bar" only at the top.
  auto bar = rules("/bar\n");
  EXPECT_TRUE(bar.ignored("bar"));
  EXPECT_FALSE(bar.ignored("a/bar"));
  // "doc/*.html" anchored: not below doc/x.
  auto html = rules("doc/*html\n");
  EXPECT_TRUE(html.ignored("doc/index.html"));
  EXPECT_FALSE(html.ignored("doc/x/index.html"));
  // "exclude everything except directory foo/bar"
  auto only = rules("/*\n!/foo\n/foo/*\n!/foo/bar\n");
  EXPECT_TRUE(only.ignored("top.obj"));
  EXPECT_TRUE(only.ignored("foo/other.obj"));
  EXPECT_FALSE(only.ignored("foo/bar/keep.obj"));
  EXPECT_FALSE(only.ignored("foo/bar", true));
  // "It is not possible to re-include a file if a parent directory of that file is excluded."
  auto parent = rules("build/\n!build/keep.obj\n");
  EXPECT_TRUE(parent.ignored("build/keep.obj"));
  // Negation, comments, escapes, trailing spaces.
  auto neg = rules("# a comment\n*.tmp\n!keep.tmp\n\\#hash\n\\!bang\ntrail   \nspace\\ \n");
  EXPECT_TRUE(neg.ignored("x.tmp"));
  EXPECT_FALSE(neg.ignored("keep.tmp"));
  EXPECT_FALSE(neg.ignored("# a comment"));
  EXPECT_TRUE(neg.ignored("#hash"));
  EXPECT_TRUE(neg.ignored("!bang"));
  EXPECT_TRUE(neg.ignored("trail"));
  EXPECT_TRUE(neg.ignored("space "));
  EXPECT_FALSE(neg.ignored("space"));
  // "**" forms.
  auto stars = rules("**/cache\nabc/**\na/**/b\n");
  EXPECT_TRUE(stars.ignored("x/y/cache"));
  EXPECT_TRUE(stars.ignored("abc/d/e.obj"));
  EXPECT_TRUE(stars.ignored("a/q/r/b"));
}

TEST(IgnoreRules, NestedFilesApplyBelowTheirDirectoryAndWin) {
  IgnoreRules r;
  r.add_file("", "*.tmp\n");
  r.add_file("sub", "!keep.tmp\n/local.obj\n");
  EXPECT_TRUE(r.ignored("x.tmp"));
  EXPECT_TRUE(r.ignored("other/keep.tmp"));
  EXPECT_FALSE(r.ignored("sub/keep.tmp"));
  EXPECT_TRUE(r.ignored("sub/local.obj"));
  EXPECT_FALSE(r.ignored("local.obj"));
  EXPECT_FALSE(r.ignored("sub/deeper/local.obj"));  // anchored to sub/
}

// Every path of a small tree, ignored or not, as git check-ignore says.
TEST(IgnoreRules, AgreesWithGitCheckIgnore) {
  ASSERT_EQ(std::system("git --version >/dev/null 2>&1"), 0) << "git is needed to compare with";
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("mvcs-ignore-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto write = [&](const std::string& rel, const std::string& text) {
    fs::create_directories((dir / rel).parent_path());
    std::ofstream(dir / rel) << text;
  };
  std::string root = "# meshes we bake\n*.bak\n!important.bak\n/out/\nrenders/**/tmp\n**/cache/\ndoc/*.png\n"
                     "v[0-9].obj\n\\#*\nscratch \n";
  std::string sub = "!*.bak\nlocal/\n*.ply\n";
  write(".mvcsignore", root);
  write(".gitignore", root);
  write("parts/.mvcsignore", sub);
  write("parts/.gitignore", sub);
  std::vector<std::string> files = {
      "a.obj", "a.bak", "important.bak", "out/x.obj", "x/out/y.obj", "renders/tmp", "renders/a/b/tmp",
      "renders/a/tmpx", "cache/z", "q/cache/z", "doc/a.png", "doc/s/a.png", "v1.obj", "v10.obj", "#notes",
      "scratch", "parts/a.bak", "parts/local/x.obj", "parts/x.ply", "parts/deep/y.ply", "parts/v2.obj", "b.ply"};
  for (const auto& f : files) write(f, "x");
  ASSERT_EQ(std::system(("cd '" + dir.string() + "' && git init -q . 2>/dev/null").c_str()), 0);
  IgnoreRules r = IgnoreRules::load(dir);
  for (const auto& f : files) {
    int rc = std::system(("cd '" + dir.string() + "' && git check-ignore -q '" + f + "'").c_str());
    bool git_ignores = WEXITSTATUS(rc) == 0;
    EXPECT_EQ(r.ignored(f), git_ignores) << f;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mvcs::vcs
