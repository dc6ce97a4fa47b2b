// The library side of `mvcs merge`, on the LMDB store and on the in-memory store alike:
// merge bases, fast-forwards, path-level rules (adds, deletes, renames, blobs), mesh
// region merges and conflicts, the merge in progress (status, resolve, add, rm, continue,
// abort), refusals that change nothing, hooks, and a real 3D-printed part's history.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/MeshCheck.h"
#include "core/MeshFile.h"
#include "core/merge/ConflictSides.h"
#include "vcs/ops/Add.h"
#include "vcs/history/Blame.h"
#include "vcs/ops/Branches.h"
#include "vcs/ops/Checkout.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Fsck.h"
#include "vcs/repo/Hooks.h"
#include "vcs/ops/Merge.h"
#include "vcs/history/MergeBase.h"
#include "vcs/ops/Move.h"
#include "vcs/ops/Remove.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Repository.h"
#include "vcs/ops/Reset.h"
#include "vcs/ops/Status.h"
#include "tests/SharedData.h"
#include "tests/vcs/StoreTest.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;
using core::merge::Side;
using objects::ObjectId;

// An n x n grid of unit quads in z = 0, with vertex (i, j) lifted by lift[{i, j}].
std::string grid_obj(int n, const std::map<std::pair<int, int>, double>& lift = {}) {
  std::ostringstream s;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      auto it = lift.find({i, j});
      s << "v " << i << " " << j << " " << (it == lift.end() ? 0.0 : it->second) << "\n";
    }
  auto v = [&](int i, int j) { return j * (n + 1) + i + 1; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s << "f " << v(i, j) << " " << v(i + 1, j) << " " << v(i + 1, j + 1) << " " << v(i, j + 1) << "\n";
  return s.str();
}

class MergeFlow : public StoreTest {
 protected:
  objects::Signature who() { return {"Tester", "t@example.com", 1700000000 + ++clock_, 0}; }
  MergeOptions options() {
    MergeOptions o;
    o.author = o.committer = who();
    return o;
  }
  void write(const std::string& path, const std::string& bytes) {
    fs::create_directories((work_ / path).parent_path());
    std::ofstream(work_ / path, std::ios::binary) << bytes;
  }
  std::string read(const std::string& path) {
    std::ifstream in(work_ / path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  ObjectId commit_all(const std::string& message) {
    add(*repo_, {""});
    CommitOptions o;
    o.message = message;
    o.author = o.committer = who();
    return create_commit(*repo_, o).id;
  }
  void reset_to(const ObjectId& c) { reset(*repo_, c.hex(), ResetMode::Hard); }
  void to(const std::string& branch) { switch_to(*repo_, branch, false, false, std::nullopt); }
  void branch(const std::string& name) { create_branch(*repo_, name, "HEAD"); }
  std::vector<ObjectId> parents(const ObjectId& c) {
    RepoTransaction t(*repo_, false);
    return t.store.commit(c).parents;
  }
  // Every regular file of the work tree (but .mvcs) with its bytes.
  std::map<std::string, std::string> snapshot() {
    std::map<std::string, std::string> out;
    for (auto& e : fs::recursive_directory_iterator(work_)) {
      std::string rel = fs::relative(e.path(), work_).generic_string();
      if (rel.rfind(".mvcs", 0) == 0 || !e.is_regular_file()) continue;
      out[rel] = read(rel);
    }
    return out;
  }
  std::string refs_and_index() {
    RepoTransaction t(*repo_, false);
    std::string s = t.refs.raw("HEAD").value_or("") + "|" + t.refs.resolve("HEAD")->hex();
    for (const auto& [p, e] : t.index.all()) s += "|" + p + "=" + e.content.hex();
    return s;
  }
  void expect_sound() {
    FsckReport r = fsck(*repo_);
    EXPECT_TRUE(r.problems.empty()) << (r.problems.empty() ? "" : r.problems[0]);
  }
  core::Mesh mesh_at(const std::string& path) { return test::load_mesh(work_ / path); }
  // Branches `other` off here; ours gets `ours` at grid.obj, theirs gets `theirs`.
  void diverge(const std::map<std::pair<int, int>, double>& ours, const std::map<std::pair<int, int>, double>& theirs) {
    write("grid.obj", grid_obj(8));
    write("notes.txt", "base\n");
    commit_all("base");
    branch("other");
    write("grid.obj", grid_obj(8, ours));
    commit_all("ours");
    to("other");
    write("grid.obj", grid_obj(8, theirs));
    commit_all("theirs");
    to("main");
  }

  int64_t clock_ = 0;
};

TEST_P(MergeFlow, MergeBaseIsTheBestCommonAncestor) {
  write("a.txt", "1\n");
  ObjectId root = commit_all("root");
  branch("side");
  write("a.txt", "2\n");
  ObjectId m1 = commit_all("main 1");
  to("side");
  write("b.txt", "x\n");
  ObjectId s1 = commit_all("side 1");
  RepoTransaction t(*repo_, false);
  EXPECT_EQ(merge_base(t.store, m1, s1), root);
  EXPECT_EQ(merge_base(t.store, s1, root), root);
  EXPECT_EQ(merge_base(t.store, root, s1), root);
  EXPECT_EQ(merge_base(t.store, m1, m1), m1);
}

TEST_P(MergeFlow, FastForwardUpToDateAndNoFf) {
  write("grid.obj", grid_obj(4));
  ObjectId a = commit_all("a");
  branch("topic");
  to("topic");
  write("grid.obj", grid_obj(4, {{{1, 1}, 0.5}}));
  ObjectId b = commit_all("b");
  to("main");
  MergeResult r = merge(*repo_, "topic", options());
  EXPECT_EQ(r.kind, MergeResult::Kind::FastForward);
  EXPECT_EQ(r.commit, b);
  EXPECT_EQ(mesh_at("grid.obj").positions,
            core::read_mesh(grid_obj(4, {{{1, 1}, 0.5}}), core::MeshFormat::Obj, "b.obj").positions);
  EXPECT_EQ(merge(*repo_, "topic", options()).kind, MergeResult::Kind::UpToDate);
  EXPECT_EQ(merge(*repo_, a.hex(), options()).kind, MergeResult::Kind::UpToDate);

  // --no-ff: a merge commit even though a fast-forward was possible.
  reset_to(a);
  MergeOptions o = options();
  o.no_ff = true;
  r = merge(*repo_, "topic", o);
  ASSERT_EQ(r.kind, MergeResult::Kind::Merged);
  EXPECT_EQ(parents(*r.commit), (std::vector<ObjectId>{a, b}));
  EXPECT_EQ(r.message, "Merge branch 'topic'\n");
  EXPECT_TRUE(status(*repo_).clean());
  expect_sound();
}

TEST_P(MergeFlow, MeshEditsApartMergeIntoOneMeshWithTwoParents) {
  diverge({{{1, 1}, 0.5}}, {{{6, 6}, -0.25}});
  ObjectId ours = *head_commit(*repo_);
  MergeResult r = merge(*repo_, "other", options());
  ASSERT_EQ(r.kind, MergeResult::Kind::Merged);
  EXPECT_EQ(parents(*r.commit)[0], ours);
  ASSERT_EQ(r.paths.size(), 1u);
  EXPECT_EQ(r.paths[0].how, PathMerge::How::MeshMerged);
  core::Mesh want = core::read_mesh(grid_obj(8, {{{1, 1}, 0.5}, {{6, 6}, -0.25}}), core::MeshFormat::Obj, "want.obj");
  core::Mesh got = mesh_at("grid.obj");
  EXPECT_EQ(got.positions, want.positions);
  EXPECT_EQ(got.corner_vertices, want.corner_vertices);
  EXPECT_EQ(read("notes.txt"), "base\n");
  EXPECT_TRUE(status(*repo_).clean());
  // Blame credits each side's faces to the commit that made them, none to the merge.
  Blame b = blame(*repo_, "grid.obj");
  std::map<std::string, size_t> faces_by_subject;
  for (const auto& c : b.commits) faces_by_subject[c.commit.message] = c.faces;
  EXPECT_EQ(faces_by_subject["ours\n"], 4u);
  EXPECT_EQ(faces_by_subject["theirs\n"], 4u);
  EXPECT_EQ(faces_by_subject["base\n"], 64u - 8u);
  EXPECT_EQ(faces_by_subject.count("Merge branch 'other'\n"), 0u);
  expect_sound();
}

TEST_P(MergeFlow, PathLevelAddsDeletesRenamesAndBlobs) {
  write("grid.obj", grid_obj(8));
  write("keep.txt", "keep\n");
  write("gone.txt", "gone\n");
  write("same.txt", "same\n");
  commit_all("base");
  branch("other");
  // Ours renames the mesh and changes a blob; theirs edits the mesh, deletes a file,
  // adds one, and makes the same blob change as ours.
  move(*repo_, "grid.obj", "renamed.obj", false);
  write("keep.txt", "keep, ours\n");
  write("same.txt", "same, both\n");
  commit_all("ours");
  to("other");
  write("grid.obj", grid_obj(8, {{{3, 3}, 1.0}}));
  remove(*repo_, {"gone.txt"}, {});
  write("new/theirs.txt", "new\n");
  write("same.txt", "same, both\n");
  commit_all("theirs");
  to("main");
  MergeResult r = merge(*repo_, "other", options());
  ASSERT_EQ(r.kind, MergeResult::Kind::Merged);
  EXPECT_FALSE(fs::exists(work_ / "grid.obj"));
  EXPECT_EQ(mesh_at("renamed.obj").positions, core::read_mesh(grid_obj(8, {{{3, 3}, 1.0}}), core::MeshFormat::Obj, "x.obj").positions);
  EXPECT_EQ(read("keep.txt"), "keep, ours\n");
  EXPECT_EQ(read("same.txt"), "same, both\n");
  EXPECT_FALSE(fs::exists(work_ / "gone.txt"));
  EXPECT_EQ(read("new/theirs.txt"), "new\n");
  bool followed = false;
  for (const auto& p : r.paths) followed |= p.path == "renamed.obj" && p.renamed_from == std::optional<std::string>("grid.obj");
  EXPECT_TRUE(followed);
  EXPECT_TRUE(status(*repo_).clean());
  expect_sound();
}

TEST_P(MergeFlow, ConflictsStopAndResolveContinueCommits) {
  diverge({{{1, 1}, 0.5}, {{6, 6}, 0.5}}, {{{1, 1}, -0.5}, {{6, 1}, 0.75}});
  to("other");
  write("notes.txt", "theirs\n");
  ObjectId theirs = commit_all("theirs notes");
  to("main");
  write("notes.txt", "ours\n");
  ObjectId ours = commit_all("ours notes");

  MergeResult r = merge(*repo_, "other", options());
  ASSERT_EQ(r.kind, MergeResult::Kind::Conflicted);
  ASSERT_EQ(r.unmerged.size(), 2u);
  EXPECT_EQ(*head_commit(*repo_), ours);  // nothing committed
  // The mesh: theirs' (6,1) lift merged, (6,6) from ours, and the (1,1) conflict from ours,
  // with theirs' side of it after ours' vertices (conflict groups).
  core::Mesh partial = mesh_at("grid.obj");
  const std::vector<double> expected = core::read_mesh(grid_obj(8, {{{1, 1}, 0.5}, {{6, 6}, 0.5}, {{6, 1}, 0.75}}),
                                                       core::MeshFormat::Obj, "p.obj").positions;
  ASSERT_GE(partial.positions.size(), expected.size());
  EXPECT_EQ(std::vector<double>(partial.positions.begin(), partial.positions.begin() + expected.size()), expected);
  ASSERT_EQ(core::merge::conflict_groups(partial).size(), 1u);
  EXPECT_TRUE(core::merge::conflict_groups(partial)[0].both());
  EXPECT_EQ(read("notes.txt"), "ours\n");
  EXPECT_EQ(read("notes.txt.theirs"), "theirs\n");

  Status s = status(*repo_);
  ASSERT_TRUE(s.merge);
  EXPECT_EQ(s.merge->theirs, theirs);
  EXPECT_TRUE(s.unstaged.empty());
  EXPECT_TRUE(s.untracked.empty());
  const UnmergedPath* mesh = nullptr;
  for (const auto& u : s.merge->unmerged)
    if (u.path == "grid.obj") mesh = &u;
  ASSERT_TRUE(mesh);
  ASSERT_EQ(mesh->kind, UnmergedPath::Kind::Mesh);
  ASSERT_EQ(mesh->conflicts.size(), 1u);
  EXPECT_EQ(mesh->conflicts[0].number, 1u);
  EXPECT_GT(mesh->conflicts[0].ours_faces, 0u);
  EXPECT_LE(mesh->conflicts[0].box.lo[0], 1.0);
  EXPECT_GE(mesh->conflicts[0].box.hi[0], 1.0);

  // Operations that would lose the merge refuse; continue refuses while paths are unmerged.
  EXPECT_THROW(merge(*repo_, "other", options()), Error);
  CommitOptions co;
  co.message = "x";
  co.author = co.committer = who();
  EXPECT_THROW(create_commit(*repo_, co), Error);
  EXPECT_THROW(switch_to(*repo_, "other", false, false, std::nullopt), Error);
  try {
    continue_merge(*repo_, options());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Conflict);
  }
  EXPECT_THROW(resolve(*repo_, "grid.obj", ResolveChoice{std::nullopt, {{2, Side::Theirs}}}), Error);
  EXPECT_THROW(resolve(*repo_, "notes.txt", ResolveChoice{std::nullopt, {{1, Side::Theirs}}}), Error);
  EXPECT_THROW(resolve(*repo_, "nothing.obj", ResolveChoice{Side::Ours, {}}), Error);

  ResolveResult rr = resolve(*repo_, "grid.obj", ResolveChoice{std::nullopt, {{1, Side::Theirs}}});
  EXPECT_TRUE(rr.resolved);
  EXPECT_EQ(mesh_at("grid.obj").positions, core::read_mesh(grid_obj(8, {{{1, 1}, -0.5}, {{6, 6}, 0.5}, {{6, 1}, 0.75}}),
                                                           core::MeshFormat::Obj, "q.obj").positions);
  // A hand edit staged with add settles the blob and removes notes.txt.theirs.
  write("notes.txt", "both\n");
  AddResult ar = add(*repo_, {"notes.txt"});
  EXPECT_EQ(ar.resolved, std::vector<std::string>{"notes.txt"});
  EXPECT_FALSE(fs::exists(work_ / "notes.txt.theirs"));
  MergeResult c = continue_merge(*repo_, options());
  ASSERT_EQ(c.kind, MergeResult::Kind::Merged);
  EXPECT_EQ(parents(*c.commit), (std::vector<ObjectId>{ours, theirs}));
  EXPECT_FALSE(status(*repo_).merge);
  EXPECT_TRUE(status(*repo_).clean());
  expect_sound();
}

TEST_P(MergeFlow, AbortRestoresThePreMergeStateExactly) {
  diverge({{{1, 1}, 0.5}}, {{{1, 1}, -0.5}, {{6, 6}, 0.25}});
  to("other");
  write("notes.txt", "theirs\n");
  write("added-by-theirs.obj", grid_obj(2));
  commit_all("theirs 2");
  to("main");
  write("notes.txt", "ours\n");
  commit_all("ours 2");
  write("untracked.txt", "mine\n");
  write("local.txt", "local\n");
  commit_all("local");
  write("local.txt", "unstaged edit\n");  // a local change the merge does not touch
  auto files = snapshot();
  std::string refs = refs_and_index();

  MergeResult r = merge(*repo_, "other", options());
  ASSERT_EQ(r.kind, MergeResult::Kind::Conflicted);
  EXPECT_TRUE(fs::exists(work_ / "added-by-theirs.obj"));
  abort_merge(*repo_);
  EXPECT_EQ(snapshot(), files);
  EXPECT_EQ(refs_and_index(), refs);
  EXPECT_FALSE(status(*repo_).merge);
  EXPECT_THROW(abort_merge(*repo_), Error);
  expect_sound();
}

TEST_P(MergeFlow, RefusesOverLocalChangesAndChangesNothing) {
  diverge({{{1, 1}, 0.5}}, {{{6, 6}, 0.5}});
  // Staged changes anywhere.
  write("extra.txt", "x\n");
  add(*repo_, {"extra.txt"});
  auto files = snapshot();
  std::string refs = refs_and_index();
  try {
    merge(*repo_, "other", options());
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::WouldOverwrite);
  }
  EXPECT_EQ(snapshot(), files);
  EXPECT_EQ(refs_and_index(), refs);
  remove(*repo_, {"extra.txt"}, {true, true});
  fs::remove(work_ / "extra.txt");
  // An unstaged change to a path the merge writes.
  write("grid.obj", grid_obj(8, {{{4, 4}, 2.0}}));
  files = snapshot();
  refs = refs_and_index();
  EXPECT_THROW(merge(*repo_, "other", options()), Error);
  EXPECT_EQ(snapshot(), files);
  EXPECT_EQ(refs_and_index(), refs);
  // No identity: a merge that must commit refuses before writing anything.
  write("grid.obj", grid_obj(8, {{{1, 1}, 0.5}}));
  files = snapshot();
  MergeOptions anonymous;
  EXPECT_THROW(merge(*repo_, "other", anonymous), Error);
  EXPECT_EQ(snapshot(), files);
  EXPECT_FALSE(status(*repo_).merge);
  expect_sound();
}

TEST_P(MergeFlow, ModifyDeleteAndFavour) {
  write("grid.obj", grid_obj(8));
  write("notes.txt", "base\n");
  commit_all("base");
  branch("other");
  write("grid.obj", grid_obj(8, {{{1, 1}, 0.5}}));
  write("notes.txt", "ours\n");
  commit_all("ours");
  to("other");
  remove(*repo_, {"grid.obj"}, {});
  write("notes.txt", "theirs\n");
  commit_all("theirs");
  to("main");
  // -X theirs settles the blob but not modify/delete, as in git.
  MergeOptions o = options();
  o.favour = Side::Theirs;
  MergeResult r = merge(*repo_, "other", o);
  ASSERT_EQ(r.kind, MergeResult::Kind::Conflicted);
  ASSERT_EQ(r.unmerged.size(), 1u);
  EXPECT_EQ(r.unmerged[0].kind, UnmergedPath::Kind::DeletedByThem);
  EXPECT_EQ(read("notes.txt"), "theirs\n");
  EXPECT_TRUE(fs::exists(work_ / "grid.obj"));  // the modified side stays
  remove(*repo_, {"grid.obj"}, {});             // rm settles it as deleted
  MergeResult c = continue_merge(*repo_, options());
  ASSERT_EQ(c.kind, MergeResult::Kind::Merged);
  EXPECT_FALSE(fs::exists(work_ / "grid.obj"));
  EXPECT_TRUE(status(*repo_).clean());
  expect_sound();
}

TEST_P(MergeFlow, RenameAgainstDeleteConflicts) {
  write("grid.obj", grid_obj(8));
  commit_all("base");
  branch("other");
  move(*repo_, "grid.obj", "hull.obj", false);
  commit_all("ours renames");
  to("other");
  remove(*repo_, {"grid.obj"}, {});
  commit_all("theirs deletes");
  to("main");
  MergeResult r = merge(*repo_, "other", options());
  ASSERT_EQ(r.kind, MergeResult::Kind::Conflicted);
  ASSERT_EQ(r.unmerged.size(), 1u);
  EXPECT_EQ(r.unmerged[0].path, "hull.obj");
  EXPECT_EQ(r.unmerged[0].kind, UnmergedPath::Kind::DeletedByThem);
  EXPECT_TRUE(fs::exists(work_ / "hull.obj"));
  ResolveResult rr = resolve(*repo_, "hull.obj", ResolveChoice{Side::Ours, {}});
  EXPECT_TRUE(rr.resolved);
  ASSERT_EQ(continue_merge(*repo_, options()).kind, MergeResult::Kind::Merged);
  EXPECT_TRUE(fs::exists(work_ / "hull.obj"));
  EXPECT_FALSE(fs::exists(work_ / "grid.obj"));
  EXPECT_TRUE(status(*repo_).clean());
  expect_sound();
}

TEST_P(MergeFlow, FavourSettlesMeshConflicts) {
  diverge({{{1, 1}, 0.5}}, {{{1, 1}, -0.5}, {{6, 6}, 0.25}});
  MergeOptions o = options();
  o.favour = Side::Theirs;
  MergeResult r = merge(*repo_, "other", o);
  ASSERT_EQ(r.kind, MergeResult::Kind::Merged);
  EXPECT_EQ(r.paths[0].conflicts_favoured, 1u);
  EXPECT_EQ(mesh_at("grid.obj").positions,
            core::read_mesh(grid_obj(8, {{{1, 1}, -0.5}, {{6, 6}, 0.25}}), core::MeshFormat::Obj, "t.obj").positions);
  expect_sound();
}

TEST_P(MergeFlow, PreMergeCommitHookCanRefuseAndPostMergeRuns) {
  diverge({{{1, 1}, 0.5}}, {{{6, 6}, 0.5}});
  fs::create_directories(repo_->dir() / "hooks");
  auto hook = [&](const std::string& name, const std::string& body) {
    std::ofstream(repo_->dir() / "hooks" / name) << "#!/bin/sh\n" << body;
    ::chmod((repo_->dir() / "hooks" / name).c_str(), 0755);
  };
  hook("pre-merge-commit", "exit 1\n");
  hook("post-merge", "echo \"$1\" > \"$MVCS_WORK_TREE/post-merge-ran\"\n");
  MergeResult r = merge(*repo_, "other", options());
  EXPECT_EQ(r.kind, MergeResult::Kind::HookRefused);
  ASSERT_TRUE(status(*repo_).merge);
  EXPECT_TRUE(status(*repo_).merge->unmerged.empty());
  EXPECT_FALSE(fs::exists(work_ / "post-merge-ran"));
  MergeOptions skip = options();
  skip.verify = false;
  MergeResult c = continue_merge(*repo_, skip);
  EXPECT_EQ(c.kind, MergeResult::Kind::Merged);
  EXPECT_EQ(read("post-merge-ran"), "0\n");
  expect_sound();
}

// Two branches of a real 3D-printed part: one takes the next revision of the STL's
// history, the other the one after. The merge must finish (clean or conflicted) with a
// valid mesh in the work tree, and again after each way of resolving it.
TEST_P(MergeFlow, RealPrintedPartHistoryMergesToAValidMesh) {
  for (std::string part : {"prusa-i3_x-carriage", "mendel90_sturdy_x_carriage"}) {
    SCOPED_TRACE(part);
    TearDown();
    SetUp();
    fs::path h = test::shared_data() / "histories" / part;
    fs::copy_file(h / "0002.obj", work_ / "part.obj");
    commit_all("0002");
    branch("other");
    fs::copy_file(h / "0003.obj", work_ / "part.obj", fs::copy_options::overwrite_existing);
    commit_all("0003");
    to("other");
    fs::copy_file(h / "0004.obj", work_ / "part.obj", fs::copy_options::overwrite_existing);
    commit_all("0004");
    to("main");
    // With conflicts pending, the file shows both sides of each (their faces may coincide
    // and theirs' side has vertices of its own); settled, it is one clean mesh.
    auto valid = [&](bool pending = false) {
      core::Mesh m = mesh_at("part.obj");
      EXPECT_EQ(core::mesh_problem(m), "");
      EXPECT_GT(m.face_count(), 0u);
      auto groups = core::merge::conflict_groups(m);
      if (pending) {
        EXPECT_FALSE(groups.empty());
        for (const auto& g : groups) EXPECT_TRUE(g.both()) << "conflict " << g.number;
        return;
      }
      EXPECT_TRUE(groups.empty());
      std::vector<bool> used(m.vertex_count());
      for (uint32_t v : m.corner_vertices) used[v] = true;
      EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << "orphaned vertices";
      std::set<std::vector<uint32_t>> faces;
      for (size_t f = 0; f < m.face_count(); ++f) {
        std::vector<uint32_t> c(m.corner_vertices.begin() + m.face_offsets[f], m.corner_vertices.begin() + m.face_offsets[f + 1]);
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        EXPECT_TRUE(faces.insert(c).second) << "duplicate face " << f;
      }
    };
    MergeResult r = merge(*repo_, "other", options());
    ASSERT_TRUE(r.kind == MergeResult::Kind::Merged || r.kind == MergeResult::Kind::Conflicted);
    valid(r.kind == MergeResult::Kind::Conflicted);
    if (r.kind == MergeResult::Kind::Conflicted) {
      ASSERT_EQ(r.unmerged.size(), 1u);
      ASSERT_FALSE(r.unmerged[0].conflicts.size() == 0);
      ResolveResult one = resolve(*repo_, "part.obj", ResolveChoice{std::nullopt, {{1, Side::Theirs}}});
      valid(!one.resolved);
      EXPECT_EQ(one.resolved, r.unmerged[0].conflicts.size() == 1);
      if (!one.resolved) {
        resolve(*repo_, "part.obj", ResolveChoice{Side::Theirs, {}});
        valid();
      }
      continue_merge(*repo_, options());
    }
    EXPECT_TRUE(status(*repo_).clean());
    expect_sound();
  }
}

INSTANTIATE_TEST_SUITE_P(Stores, MergeFlow, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Lmdb" : "Memory"; });

}  // namespace
}  // namespace mvcs::vcs
