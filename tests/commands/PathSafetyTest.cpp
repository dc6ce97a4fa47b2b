// End-to-end path safety: nothing mvcs does may read or write outside the work tree or
// into .mvcs, whatever the paths typed, the symbolic links in the work tree, or the
// entry names of a (crafted) tree object. The crafted objects are written with the
// library into a repository made by the CLI; everything else runs the real CLI.
#include <gtest/gtest.h>

#include "objects/Commit.h"
#include "objects/Tree.h"
#include "tests/commands/CliHarness.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Repository.h"

namespace mvcs::test {
namespace {

constexpr const char* kTri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
constexpr const char* kTri2 = "v 0 0 0\nv 2 0 0\nv 0 2 0\nf 1 2 3\n";

class PathSafetyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    outside = h.root() / "outside";
    fs::create_directories(outside);
  }
  void symlink(const fs::path& target, const std::string& link) { fs::create_symlink(target, h.path(link)); }
  std::vector<std::string> outside_files() {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(outside)) out.push_back(e.path().lexically_relative(outside).string());
    std::sort(out.begin(), out.end());
    return out;
  }
  std::string staged_paths() {
    std::string s;
    Json st = h.status_json();
    for (const auto& c : st.at("staged")) s += c.at("path").get<std::string>() + " ";
    return s;
  }

  CliHarness h;
  fs::path outside;  // a directory beside the work tree
};

TEST_F(PathSafetyTest, AddDoesNotFollowSymlinkToFileOutside) {
  write_whole_file(outside / "secret.obj", kTri);
  symlink(outside / "secret.obj", "link.obj");
  CliResult r = h.run({"add", "link.obj"});
  EXPECT_NE(r.exit, 1) << r.describe();
  EXPECT_TRUE(r.exit == 0 || r.exit == kExitError) << r.describe();
  if (r.exit == kExitError) {
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_EQ(staged_paths(), "") << "a symlink's target was staged";
  CliResult all = h.run({"add", "."});
  EXPECT_EQ(all.exit, 0) << all.describe();
  EXPECT_EQ(staged_paths(), "") << "add . followed a symlink";
  CliResult c = h.run({"commit", "-m", "x"});
  EXPECT_EQ(c.exit, kExitNo) << c.describe();
  EXPECT_EQ(outside_files(), (std::vector<std::string>{"secret.obj"}));
}

// git: "fatal: pathspec 'linkdir/secret.obj' is beyond a symbolic link".
TEST_F(PathSafetyTest, AddRefusesPathsBeyondASymlinkedDirectory) {
  write_whole_file(outside / "secret.obj", kTri);
  write_whole_file(outside / "deeper" / "more.obj", kTri2);
  symlink(outside, "linkdir");
  CliResult r = h.run({"add", "linkdir/secret.obj"});
  EXPECT_EQ(r.exit, kExitError) << "a file beyond a symlinked directory was accepted\n" << r.describe();
  EXPECT_TRUE(contains(r.err, "linkdir")) << r.describe();
  EXPECT_FALSE(contains(staged_paths(), "secret.obj")) << "the outside file was staged through the symlink";
  CliResult deep = h.run({"add", "linkdir/deeper/more.obj"});
  EXPECT_EQ(deep.exit, kExitError) << deep.describe();
  EXPECT_FALSE(contains(staged_paths(), "more.obj")) << "the outside file was staged through the symlink";
  EXPECT_EQ(staged_paths(), "");
}

TEST_F(PathSafetyTest, AddOfTheTreeSkipsSymlinkedDirectories) {
  write_whole_file(outside / "secret.obj", kTri);
  symlink(outside, "linkdir");
  h.write("real.obj", kTri2);
  CliResult dir = h.run({"add", "linkdir"});
  EXPECT_TRUE(dir.exit == 0 || dir.exit == kExitError) << dir.describe();
  EXPECT_EQ(staged_paths(), "") << "add linkdir staged the outside directory's files";
  CliResult all = h.run({"add", "."});
  EXPECT_EQ(all.exit, 0) << all.describe();
  EXPECT_EQ(staged_paths(), "real.obj ") << "add . descended into a symlinked directory";
  EXPECT_EQ(h.run({"commit", "-q", "-m", "x"}).exit, 0);
  Json tree = h.json_of({"cat-object", "--json", h.json_of({"cat-object", "--json", "HEAD"}).at("tree").get<std::string>()});
  ASSERT_EQ(tree.at("entries").size(), 1u);
  EXPECT_EQ(tree.at("entries").at(0).at("name").get<std::string>(), "real.obj");
}

// A tracked directory replaced by a symlink to the outside: restoring its files must not
// write through the link (git replaces the link by a directory or refuses).
TEST_F(PathSafetyTest, RestoreDoesNotWriteThroughASymlinkedDirectory) {
  h.write("dir/a.obj", kTri);
  h.write("dir/sub/b.obj", kTri2);
  ASSERT_EQ(h.run({"add", "dir"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "dir"}).exit, 0);
  fs::remove_all(h.path("dir"));
  symlink(outside, "dir");
  for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
           {"restore", "dir/a.obj"},
           {"restore", "dir"},
           {"restore", "--source", "HEAD", "dir/sub/b.obj"},
           {"checkout", "HEAD", "--", "dir/a.obj"},
           {"checkout", "HEAD", "--", "dir"},
           {"restore", "--staged", "--worktree", "dir"},
       }) {
    CliResult r = h.run(args);
    EXPECT_TRUE(r.exit == 0 || r.exit == kExitError) << r.describe();
    EXPECT_EQ(outside_files(), std::vector<std::string>{}) << "wrote outside the work tree: " << r.describe();
    if (r.exit == 0) {
      EXPECT_FALSE(fs::is_symlink(h.path("dir"))) << "restore reported success but left the symlink\n"
                                                  << r.describe();
      break;  // the link is gone; the rest would test nothing new
    }
    EXPECT_FALSE(r.err.empty());
  }
  EXPECT_EQ(outside_files(), std::vector<std::string>{});
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST_F(PathSafetyTest, SwitchDoesNotWriteThroughASymlinkedDirectory) {
  h.write("dir/a.obj", kTri);
  ASSERT_EQ(h.run({"add", "dir"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "v1"}).exit, 0);
  ASSERT_EQ(h.run({"switch", "-q", "-c", "feat"}).exit, 0);
  h.write("dir/a.obj", kTri2);
  h.write("dir/new.obj", kTri2);
  ASSERT_EQ(h.run({"add", "dir"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "v2"}).exit, 0);
  ASSERT_EQ(h.run({"switch", "-q", "main"}).exit, 0);
  // Replace dir by a link to an outside directory holding an identical a.obj, so that
  // the work tree looks unchanged through the link.
  write_whole_file(outside / "a.obj", kTri);
  fs::remove_all(h.path("dir"));
  symlink(outside, "dir");
  CliResult r = h.run({"switch", "feat"});
  EXPECT_TRUE(r.exit == 0 || r.exit == kExitError) << r.describe();
  EXPECT_EQ(read_whole_file(outside / "a.obj"), kTri) << "switch wrote through the symlink\n" << r.describe();
  EXPECT_EQ(outside_files(), (std::vector<std::string>{"a.obj"})) << r.describe();
  CliResult co = h.run({"checkout", "feat"});
  EXPECT_EQ(read_whole_file(outside / "a.obj"), kTri) << "checkout wrote through the symlink\n" << co.describe();
  EXPECT_EQ(outside_files(), (std::vector<std::string>{"a.obj"}));
}

// A tracked file replaced by a symlink: restore replaces the link, never its target.
TEST_F(PathSafetyTest, RestoreReplacesASymlinkInsteadOfWritingItsTarget) {
  h.write("a.obj", kTri);
  ASSERT_EQ(h.run({"add", "a.obj"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "a"}).exit, 0);
  write_whole_file(outside / "victim.obj", kTri2);
  h.remove("a.obj");
  symlink(outside / "victim.obj", "a.obj");
  CliResult r = h.run({"restore", "a.obj"});
  EXPECT_TRUE(r.exit == 0 || r.exit == kExitError) << r.describe();
  EXPECT_EQ(read_whole_file(outside / "victim.obj"), kTri2) << "restore wrote into the symlink's target";
  if (r.exit == 0) {
    EXPECT_FALSE(fs::is_symlink(h.path("a.obj")));
    write_whole_file(h.root() / "committed.obj", kTri);
    EXPECT_EQ(h.mesh_equal(h.root() / "committed.obj", h.path("a.obj")).exit, 0);
    std::string why;
    EXPECT_TRUE(h.status_clean(&why)) << why;
  }
}

TEST_F(PathSafetyTest, PathsLeavingTheWorkTreeAreRefused) {
  h.write("a.obj", kTri);
  h.write("sub/b.obj", kTri2);
  ASSERT_EQ(h.run({"add", "."}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "a"}).exit, 0);
  write_whole_file(outside / "x.obj", kTri);
  const std::string abs_outside = (outside / "x.obj").string();
  const std::string before_status = h.run({"status", "--json"}).out;
  for (const std::string& p : {std::string("../outside/x.obj"), std::string("sub/../../outside/x.obj"), abs_outside,
                               std::string(".."), std::string("../"), std::string("/")}) {
    for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
             {"add", p},
             {"rm", "-f", p},
             {"rm", "--cached", p},
             {"restore", p},
             {"restore", "--staged", p},
             {"checkout", "HEAD", "--", p},
             {"log", "--", p},
         }) {
      CliResult r = h.run(args);
      EXPECT_EQ(r.exit, kExitError) << r.describe();
      EXPECT_TRUE(contains(r.err, "outside")) << "the message should say the path is outside\n" << r.describe();
    }
  }
  EXPECT_EQ(h.run({"status", "--json"}).out, before_status);
  EXPECT_EQ(outside_files(), (std::vector<std::string>{"x.obj"}));
  EXPECT_EQ(read_whole_file(outside / "x.obj"), kTri);
  // ".." that stays inside is fine, also relative to a subdirectory.
  EXPECT_EQ(h.run({"add", "sub/../a.obj"}).exit, 0);
  CliOptions in_sub;
  in_sub.cwd = "sub";
  h.write("c.obj", kTri);
  CliResult up = h.run({"add", "../c.obj"}, in_sub);
  EXPECT_EQ(up.exit, 0) << up.describe();
  EXPECT_TRUE(contains(staged_paths(), "c.obj")) << staged_paths();
  CliResult out = h.run({"add", "../../outside/x.obj"}, in_sub);
  EXPECT_EQ(out.exit, kExitError) << out.describe();
  // Paths into .mvcs, however spelled.
  for (const std::string& p : {std::string(".mvcs"), std::string(".mvcs/config"), std::string("./.mvcs/store"),
                               std::string("sub/../.mvcs/config"), h.path(".mvcs").string()}) {
    for (const char* cmd : {"add", "restore"}) {
      CliResult r = h.run({cmd, p});
      EXPECT_EQ(r.exit, kExitError) << r.describe();
    }
  }
}

// ---- crafted trees -----------------------------------------------------------------

// Writes, with the library, a commit whose root tree is `root` onto branch `branch`.
std::string craft_commit(const fs::path& work, const objects::Tree& root, const std::string& branch) {
  vcs::Repository repo = vcs::Repository::open(work);
  vcs::RepoTransaction t(repo, true);
  objects::ObjectId tree = t.store.put(objects::ObjectType::Tree, objects::encode_tree(root));
  objects::Commit c;
  c.tree = tree;
  if (auto head = t.refs.resolve(vcs::kHead)) c.parents.push_back(*head);
  c.author = c.committer = objects::Signature{"Mallory", "m@example.com", 1700000000, 0};
  c.message = "crafted\n";
  objects::ObjectId id = t.store.put(objects::ObjectType::Commit, objects::encode_commit(c));
  t.refs.update("refs/heads/" + branch, id, std::nullopt);
  t.commit();
  return id.hex();
}

objects::ObjectId put_blob(const fs::path& work, const std::string& bytes) {
  vcs::Repository repo = vcs::Repository::open(work);
  vcs::RepoTransaction t(repo, true);
  objects::ObjectId id = t.store.put(objects::ObjectType::Blob, bytes);
  t.commit();
  return id;
}

objects::ObjectId put_tree(const fs::path& work, const objects::Tree& tree) {
  vcs::Repository repo = vcs::Repository::open(work);
  vcs::RepoTransaction t(repo, true);
  objects::ObjectId id = t.store.put(objects::ObjectType::Tree, objects::encode_tree(tree));
  t.commit();
  return id;
}

objects::TreeEntry entry(const std::string& name, objects::EntryKind kind, const objects::ObjectId& id) {
  objects::TreeEntry e;
  e.name = name;
  e.kind = kind;
  e.id = id;
  e.content = id;
  return e;
}

class CraftedTreeTest : public PathSafetyTest {
 protected:
  void SetUp() override {
    PathSafetyTest::SetUp();
    h.write("a.txt", "honest\n");
    ASSERT_EQ(h.run({"add", "a.txt"}).exit, 0);
    ASSERT_EQ(h.run({"commit", "-q", "-m", "honest"}).exit, 0);
    config_before = h.read(".mvcs/config");
    honest_head = h.commit_ids().front();
  }

  // Every way of getting `branch`'s files into the work tree must refuse, write nothing
  // outside or into .mvcs, and leave HEAD alone; fsck must call the tree bad.
  void expect_refused_everywhere(const std::string& branch, const std::vector<fs::path>& must_not_exist) {
    for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
             {"switch", branch},
             {"checkout", branch},
             {"switch", "--detach", branch},
             {"checkout", branch, "--", "."},
             {"restore", "--source", branch, "."},
             {"restore", "--source", branch, "--staged", "--worktree", "."},
         }) {
      CliResult r = h.run(args);
      EXPECT_EQ(r.signal, 0) << "mvcs crashed\n" << r.describe();
      EXPECT_EQ(r.exit, kExitError) << "a tree with unsafe names was checked out\n" << r.describe();
      for (const auto& p : must_not_exist) EXPECT_FALSE(fs::exists(fs::symlink_status(p))) << p << " was written";
      EXPECT_EQ(h.read(".mvcs/config"), config_before) << ".mvcs/config was overwritten";
      Json s = h.status_json();
      EXPECT_EQ(s.at("branch").is_string() ? s.at("branch").get<std::string>() : "(detached)", "main");
      EXPECT_EQ(s.at("head").is_string() ? s.at("head").get<std::string>() : "", honest_head);
      EXPECT_EQ(h.read("a.txt"), "honest\n");
    }
    CliResult fsck = h.run({"fsck"});
    EXPECT_EQ(fsck.exit, kExitNo) << "fsck must report the unsafe tree\n" << fsck.describe();
  }

  std::string config_before, honest_head;
};

TEST_F(CraftedTreeTest, DotDotEntryCannotEscape) {
  objects::ObjectId blob = put_blob(h.work(), "pwned\n");
  objects::Tree inner{{entry("pwned.txt", objects::EntryKind::Blob, blob)}};
  objects::ObjectId inner_id = put_tree(h.work(), inner);
  objects::Tree root{{entry("..", objects::EntryKind::Tree, inner_id), entry("a.txt", objects::EntryKind::Blob, blob)}};
  craft_commit(h.work(), root, "evil");
  expect_refused_everywhere("evil", {h.root() / "pwned.txt"});
}

TEST_F(CraftedTreeTest, SlashInEntryNameCannotEscape) {
  objects::ObjectId blob = put_blob(h.work(), "pwned\n");
  objects::Tree root{{entry("../escape.txt", objects::EntryKind::Blob, blob)}};
  craft_commit(h.work(), root, "evil");
  expect_refused_everywhere("evil", {h.root() / "escape.txt"});
}

TEST_F(CraftedTreeTest, AbsoluteEntryNameCannotEscape) {
  objects::ObjectId blob = put_blob(h.work(), "pwned\n");
  const fs::path target = h.root() / "abs-escape.txt";
  objects::Tree root{{entry(target.string(), objects::EntryKind::Blob, blob)}};
  craft_commit(h.work(), root, "evil");
  expect_refused_everywhere("evil", {target});
}

TEST_F(CraftedTreeTest, DotMvcsEntryCannotOverwriteTheRepository) {
  objects::ObjectId cfg = put_blob(h.work(), "[core]\n\tformatversion = 99\n");
  objects::Tree inner{{entry("config", objects::EntryKind::Blob, cfg)}};
  objects::ObjectId inner_id = put_tree(h.work(), inner);
  objects::Tree root{{entry(".mvcs", objects::EntryKind::Tree, inner_id)}};
  craft_commit(h.work(), root, "evil");
  expect_refused_everywhere("evil", {});
  // The repository still opens (its config was not replaced).
  EXPECT_EQ(h.run({"status", "-q"}).exit, 0);
}

TEST_F(CraftedTreeTest, DotEntryAndBackslashAreRefused) {
  objects::ObjectId blob = put_blob(h.work(), "pwned\n");
  objects::Tree root{{entry(".", objects::EntryKind::Blob, blob), entry("..\\x.txt", objects::EntryKind::Blob, blob)}};
  craft_commit(h.work(), root, "evil");
  expect_refused_everywhere("evil", {h.root() / "x.txt"});
}

}  // namespace
}  // namespace mvcs::test
