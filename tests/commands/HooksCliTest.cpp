// End-to-end hooks: git's names, arguments and meaning through commit, switch and
// checkout; failing pre-commit / commit-msg change nothing; --no-verify; and the sample
// hooks shipped in hooks/ (mesh lint, thumbnail).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include "core/render/Image.h"
#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

class HooksCli : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    h.copy_in(boxship(10), "ship.obj");
    h.must({"add", "ship.obj"});
    h.must({"commit", "-q", "-m", "base"});
  }
  void hook(const std::string& name, const std::string& script) {
    h.write(".mvcs/hooks/" + name, script);
    ::chmod(h.path(".mvcs/hooks/" + name).c_str(), 0755);
  }
  void install_sample(const std::string& sample, const std::string& as) {
    h.copy_in(fs::path(MVCS_SOURCE_DIR) / "hooks" / sample, ".mvcs/hooks/" + as);
    ::chmod(h.path(".mvcs/hooks/" + as).c_str(), 0755);
  }
  CliHarness h;
};

TEST_F(HooksCli, FailingPreCommitAbortsWithNothingChangedEvenWithAll) {
  hook("pre-commit", "#!/bin/sh\necho 'lint says no' >&2\nexit 1\n");
  std::string head = h.commit_ids()[0];
  h.copy_in(boxship(60), "ship.obj");
  std::string before = h.run({"status", "--json"}).out;
  CliResult r = h.run({"commit", "-a", "-m", "nope"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "lint says no")) << r.err;
  EXPECT_TRUE(contains(r.err, "pre-commit hook failed")) << r.err;
  EXPECT_EQ(h.commit_ids()[0], head);
  EXPECT_EQ(h.run({"status", "--json"}).out, before);  // -a's staging undone too
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
  // --no-verify skips it.
  h.must({"commit", "-q", "-a", "--no-verify", "-m", "anyway"});
  EXPECT_NE(h.commit_ids()[0], head);
}

TEST_F(HooksCli, CommitMsgGetsTheMessageFileMayEditItOrRefuse) {
  hook("commit-msg", "#!/bin/sh\n"
                     "grep -q 'WIP' \"$1\" && { echo 'no WIP commits' >&2; exit 1; }\n"
                     "printf '[ship] %s\\n\\nReviewed-by: hook\\n' \"$(cat \"$1\")\" > \"$1\"\n");
  h.copy_in(boxship(60), "ship.obj");
  h.must({"add", "ship.obj"});
  CliResult r = h.run({"commit", "-m", "WIP hull"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "no WIP commits")) << r.err;
  EXPECT_EQ(h.status_json().at("staged").size(), 1u);
  r = h.must({"commit", "-m", "hull"});
  EXPECT_TRUE(contains(r.out, "[ship] hull")) << r.out;
  EXPECT_EQ(h.log_json({"-n", "1"}).at(0).at("message").get<std::string>(), "[ship] hull\n\nReviewed-by: hook\n");
  // --no-verify skips commit-msg too.
  h.copy_in(boxship(90), "ship.obj");
  h.must({"commit", "-q", "-a", "--no-verify", "-m", "WIP ok"});
  EXPECT_EQ(h.log_json({"-n", "1"}).at(0).at("message").get<std::string>(), "WIP ok\n");
}

TEST_F(HooksCli, PostCommitAndPostCheckoutGetGitsArguments) {
  hook("post-commit", "#!/bin/sh\necho \"post-commit $#\" >> ../io/hooks.log\n");
  hook("post-checkout", "#!/bin/sh\necho \"post-checkout $1 $2 $3\" >> ../io/hooks.log\n");
  std::string base = h.commit_ids()[0];
  h.must({"switch", "-q", "-c", "side"});
  h.copy_in(boxship(60), "ship.obj");
  h.must({"commit", "-q", "-a", "-m", "side work"});
  std::string side = h.commit_ids()[0];
  h.must({"switch", "-q", "main"});
  h.must({"checkout", "side", "--", "ship.obj"});
  auto lines = split_lines(read_whole_file(h.io() / "hooks.log"));
  ASSERT_EQ(lines.size(), 4u) << read_whole_file(h.io() / "hooks.log");
  EXPECT_EQ(lines[0], "post-checkout " + base + " " + base + " 1");
  EXPECT_EQ(lines[1], "post-commit 0");
  EXPECT_EQ(lines[2], "post-checkout " + side + " " + base + " 1");
  EXPECT_EQ(lines[3], "post-checkout " + base + " " + base + " 0");
  // A failing post-commit changes nothing about the commit.
  hook("post-commit", "#!/bin/sh\nexit 7\n");
  h.copy_in(boxship(90), "ship.obj");
  h.must({"commit", "-q", "-a", "-m", "still committed"});
  EXPECT_EQ(h.log_json({"-n", "1"}).at(0).at("message").get<std::string>(), "still committed\n");
}

TEST_F(HooksCli, PrePushGetsGitsArgumentsAndLinesAndAFailureSendsNothing) {
  const fs::path server = h.io() / "server.mvcs";
  h.must({"init", "-q", "--bare", server.string()});
  h.must({"remote", "add", "origin", server.string()});
  hook("pre-push", "#!/bin/sh\necho \"pre-push $1 $2\" >> ../io/push.log\ncat >> ../io/push.log\n"
                   "echo 'tests are red' >&2\nexit 1\n");
  std::string head = h.commit_ids()[0];
  CliResult r = h.run({"push", "origin", "main"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "tests are red")) << r.err;
  EXPECT_TRUE(contains(r.err, "pre-push hook failed")) << r.err;
  auto lines = split_lines(read_whole_file(h.io() / "push.log"));
  ASSERT_EQ(lines.size(), 2u) << read_whole_file(h.io() / "push.log");
  EXPECT_EQ(lines[0], "pre-push origin " + server.string());
  EXPECT_EQ(lines[1], "refs/heads/main " + head + " refs/heads/main " + std::string(64, '0'));
  // Nothing reached the server: a fetch finds no branch there.
  h.must({"fetch", "-q", "origin"});
  EXPECT_EQ(h.must({"branch", "-r"}).out, "");
  // --no-verify skips the hook; then it sees the remote's old id.
  h.must({"push", "-q", "--no-verify", "origin", "main"});
  h.must({"fetch", "-q", "origin"});
  EXPECT_TRUE(contains(h.must({"branch", "-r"}).out, "origin/main"));
  hook("pre-push", "#!/bin/sh\ncat >> ../io/push2.log\n");
  h.copy_in(boxship(60), "ship.obj");
  h.must({"commit", "-q", "-a", "-m", "more"});
  h.must({"push", "-q", "origin", "main"});
  EXPECT_EQ(read_whole_file(h.io() / "push2.log"),
            "refs/heads/main " + h.commit_ids()[0] + " refs/heads/main " + head + "\n");
}

TEST_F(HooksCli, SampleMeshLintRefusesNaNAndWarnsOnTheRest) {
  install_sample("pre-commit-mesh-lint", "pre-commit");
  // Boxship passes (with warnings if any), the commit is made.
  h.copy_in(boxship(120), "ship.obj");
  h.must({"add", "ship.obj"});
  CliResult r = h.must({"commit", "-m", "clean"});
  // A mesh with a NaN vertex, an unreferenced vertex, a degenerate and non-manifold fan.
  h.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv nan 0 0\nv 0 0 1\nv 0 -1 0\nv 5 5 5\n"
                     "f 1 2 3\nf 1 2 5\nf 1 2 6\nf 1 1 2\nf 4 2 3\n");
  h.must({"add", "bad.obj"});
  std::string head = h.commit_ids()[0];
  r = h.run({"commit", "-m", "bad"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "bad.obj: error: 1 vertices with NaN coordinates (e.g. vertex 3)")) << r.err;
  EXPECT_TRUE(contains(r.out, "bad.obj: warning: 1 non-manifold edges")) << r.out;
  EXPECT_TRUE(contains(r.out, "bad.obj: warning: 2 degenerate faces")) << r.out;  // the repeat and the NaN face
  EXPECT_TRUE(contains(r.out, "bad.obj: warning: 1 unreferenced vertices (e.g. vertex 6)")) << r.out;
  EXPECT_FALSE(contains(r.out, "ship.obj")) << "only changed meshes are linted:\n" << r.out;
  EXPECT_EQ(h.commit_ids()[0], head);
  // Without the NaN it warns and commits.
  h.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nv 0 -1 0\nf 1 2 3\nf 1 2 4\nf 1 2 5\n");
  h.must({"add", "bad.obj"});
  r = h.must({"commit", "-m", "warned"});
  EXPECT_TRUE(contains(r.out, "non-manifold")) << r.out;
  // lint itself, as plumbing.
  EXPECT_EQ(h.run({"lint"}).exit, kExitOk);
  EXPECT_EQ(h.run({"lint", "nope.obj"}).exit, kExitError);
}

TEST_F(HooksCli, SampleThumbnailRendersChangedMeshes) {
  install_sample("post-commit-thumbnail", "post-commit");
  h.copy_in(boxship(200), "ship.obj");
  h.copy_in(boxship(50), "parts/dock.obj");
  h.write("notes.txt", "not a mesh\n");
  h.must({"add", "ship.obj", "parts/dock.obj", "notes.txt"});
  h.must({"commit", "-q", "-m", "two meshes"});
  std::string id = h.commit_ids()[0].substr(0, 7);
  for (const std::string& name : {id + "-ship.obj.png", id + "-parts__dock.obj.png"}) {
    fs::path png = h.path(".mvcs/thumbnails/" + name);
    ASSERT_TRUE(fs::exists(png)) << name;
    core::render::Image img = core::render::read_png(png);
    EXPECT_EQ(img.width, 256);
    EXPECT_EQ(img.height, 192);
    size_t non_white = 0;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x) non_white += !(img.at(x, y) == core::render::Rgba{255, 255, 255, 255});
    EXPECT_GT(non_white, size_t(img.width * img.height / 20)) << name << " shows the mesh";
  }
  size_t files = 0;
  for (const auto& e : fs::directory_iterator(h.path(".mvcs/thumbnails"))) files += e.is_regular_file();
  EXPECT_EQ(files, 2u);  // notes.txt is no mesh
  // The title names the commit ("ship.obj at 1a2b3c4 'two meshes'"), never "@HEAD", which
  // is false once HEAD moves: render resolves the revision, so the thumbnail is the very
  // picture `render ID:PATH` and `render PATH@HEAD` draw while HEAD is that commit.
  h.must({"render", id + ":ship.obj", "-o", "../io/by-id.png", "--size", "256x192", "-q"});
  h.must({"render", "ship.obj@HEAD", "-o", "../io/at-head.png", "--size", "256x192", "-q"});
  std::string thumb = read_whole_file(h.path(".mvcs/thumbnails/" + id + "-ship.obj.png"));
  EXPECT_EQ(thumb, read_whole_file(h.io() / "by-id.png"));
  EXPECT_EQ(thumb, read_whole_file(h.io() / "at-head.png"));
  EXPECT_TRUE(h.status_clean());
}

}  // namespace
}  // namespace mvcs::test
