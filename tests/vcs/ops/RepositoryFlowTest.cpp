// Everyday repository operations through the library, on the LMDB store and on the
// in-memory store alike.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/MeshFile.h"
#include "vcs/ops/Add.h"
#include "vcs/ops/Branches.h"
#include "vcs/ops/Checkout.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Fsck.h"
#include "vcs/ops/Gc.h"
#include "vcs/history/Log.h"
#include "vcs/ops/Remove.h"
#include "vcs/repo/Repository.h"
#include "vcs/ops/Status.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/worktree/WorkTree.h"
#include "objects/MeshSnapshot.h"
#include "tests/SharedData.h"
#include "tests/vcs/StoreTest.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

using test::boxship;
using test::load_mesh;
using test::read_file;

class RepositoryFlow : public StoreTest {
 protected:
  objects::ObjectId commit(const std::string& msg) {
    CommitOptions o;
    o.message = msg;
    o.author = o.committer = {"Tester", "t@example.com", 1700000000, 0};
    o.all = true;
    return create_commit(*repo_, o).id;
  }
  void put(const std::string& path, const fs::path& from) { fs::copy_file(from, work_ / path, fs::copy_options::overwrite_existing); }
  core::Mesh mesh_at(const std::string& path) { return load_mesh(work_ / path); }
  core::Mesh mesh_of(const fs::path& p) { return load_mesh(p); }

};

TEST_P(RepositoryFlow, CommitsCountFacesByIdentityAndLogShowsThem) {
  put("ship.obj", boxship(100));
  add(*repo_, {""});
  commit("first");
  put("ship.obj", boxship(101));
  Status s = status(*repo_);
  ASSERT_EQ(s.unstaged.size(), 1u);
  EXPECT_TRUE(s.unstaged[0].mesh);
  EXPECT_GT(s.unstaged[0].faces_added, 0u);
  commit("second");
  LogOptions lo;
  lo.with_changes = true;
  auto entries = log(*repo_, lo);
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_EQ(entries[0].commit.message, "second\n");
  ASSERT_EQ(entries[0].changes.size(), 1u);
  EXPECT_EQ(entries[0].changes[0].faces_added, s.unstaged[0].faces_added);
  EXPECT_EQ(entries[0].changes[0].faces_deleted, s.unstaged[0].faces_deleted);
  EXPECT_TRUE(status(*repo_).clean());
}

// A file whose stat data changed but whose bytes did not (touched) is read by the next
// status, found the same and re-stamped, as git refreshes its index: the one after trusts
// its stat data again. One whose size changed is a change, read but never hashed.
TEST_P(RepositoryFlow, StatusRestampsATouchedFileAndSeesAnEdit) {
  put("part.obj", test::shared_data() / "meshes" / "c3d_spot.obj");
  add(*repo_, {"part.obj"});
  commit("v1");
  // Touched a minute ago: outside any racy window once re-stamped now.
  const fs::path file = work_ / "part.obj";
  fs::last_write_time(file, fs::file_time_type::clock::now() - std::chrono::minutes(1));
  auto entry = [&] {
    RepoTransaction t(*repo_, false);
    return *t.index.get("part.obj");
  };
  FileStat on_disk;
  bool exec = false;
  ASSERT_TRUE(stat_file(file, on_disk, exec));
  ASSERT_NE(entry().stat, on_disk);
  EXPECT_TRUE(status(*repo_).clean());
  EXPECT_EQ(entry().stat, on_disk) << "the touched file was verified and re-stamped";
  EXPECT_TRUE(status(*repo_).clean());
  // An edit of another size: modified, with the face counts of its change.
  std::string bytes = read_file(file);
  bytes.insert(bytes.find("\nv ") + 1, "v 9 9 9\n");
  std::ofstream(file, std::ios::binary) << bytes;
  Status s = status(*repo_);
  ASSERT_EQ(s.unstaged.size(), 1u);
  EXPECT_EQ(s.unstaged[0].kind, PathChange::Kind::Modified);
  EXPECT_GT(s.unstaged[0].faces_added, 0u);
  EXPECT_EQ(s.unstaged[0].new_entry->content, objects::mesh_content_id(load_mesh(file)));
}

TEST_P(RepositoryFlow, SwitchRestoresEachBranchExactly) {
  put("ship.obj", boxship(50));
  add(*repo_, {""});
  commit("base");
  create_branch(*repo_, "feature", "HEAD");
  switch_to(*repo_, "feature", false, false, std::nullopt);
  put("ship.obj", boxship(200));
  commit("feature work");
  switch_to(*repo_, "main", false, false, std::nullopt);
  EXPECT_EQ(mesh_at("ship.obj"), mesh_of(boxship(50)));
  switch_to(*repo_, "feature", false, false, std::nullopt);
  EXPECT_EQ(mesh_at("ship.obj"), mesh_of(boxship(200)));
  EXPECT_TRUE(status(*repo_).clean());
}

TEST_P(RepositoryFlow, SwitchRefusesToOverwriteLocalChanges) {
  put("ship.obj", boxship(10));
  add(*repo_, {""});
  commit("base");
  create_branch(*repo_, "other", "HEAD");
  put("ship.obj", boxship(20));
  commit("main moves on");
  put("ship.obj", boxship(30));  // uncommitted
  try {
    switch_to(*repo_, "other", false, false, std::nullopt);
    FAIL() << "switch overwrote local changes";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::WouldOverwrite);
    EXPECT_NE(std::string(e.what()).find("ship.obj"), std::string::npos);
  }
  EXPECT_EQ(mesh_at("ship.obj"), mesh_of(boxship(30)));
  EXPECT_EQ(repo_->begin(false)->get(Table::Refs, "HEAD"), "ref: refs/heads/main");
}

TEST_P(RepositoryFlow, ABadMeshLeavesTheRepositoryAsItWas) {
  put("ship.obj", boxship(10));
  add(*repo_, {""});
  commit("base");
  { std::ofstream(work_ / "bad.obj") << "v 0 0 0\nf 1 2 3\n"; }
  put("ship.obj", boxship(11));
  EXPECT_THROW(add(*repo_, {""}), Error);
  Status s = status(*repo_);
  EXPECT_TRUE(s.staged.empty()) << "nothing may be staged when one file fails";
  EXPECT_TRUE(fsck(*repo_).problems.empty());
}

TEST_P(RepositoryFlow, RemoveAndRestore) {
  put("a.obj", boxship(5));
  { std::ofstream(work_ / "notes.txt") << "hello\n"; }
  add(*repo_, {""});
  commit("two files");
  remove(*repo_, {"notes.txt"}, {});
  EXPECT_FALSE(fs::exists(work_ / "notes.txt"));
  RestoreOptions staged_from_head;
  staged_from_head.staged = true;
  staged_from_head.worktree = true;
  restore(*repo_, {"notes.txt"}, staged_from_head);
  EXPECT_EQ(read_file(work_ / "notes.txt"), "hello\n");
  EXPECT_TRUE(status(*repo_).clean());
}

TEST_P(RepositoryFlow, LongHistoryUsesKeyframesAndSurvivesGc) {
  // boxship is small enough to need no keyframes, and its chain rebuilds in one pass at
  // little more than one mesh's cost; with no floor and a budget of two meshes it gets them.
  repo_->config().set("core.keyframefloor", "0");
  repo_->config().set("core.keyframefactor", "2");
  repo_->apply_config();
  std::vector<objects::ObjectId> commits;
  for (int i = 0; i <= 60; i += 2) {
    put("ship.obj", boxship(i));
    if (i == 0) add(*repo_, {""});
    commits.push_back(commit("step " + std::to_string(i)));
  }
  FsckReport before = fsck(*repo_);
  EXPECT_TRUE(before.problems.empty()) << before.problems[0];
  EXPECT_EQ(before.mesh_versions, commits.size());
  EXPECT_GE(before.keyframes, 1u) << "a keyframe whenever rebuilding costs two meshes' worth";
  {
    // Keyframes are deltas without base (tests/vcs/store/MeshChainTest.cpp: smaller).
    RepoTransaction t(*repo_, false);
    size_t seen = 0;
    t.txn->scan(Table::Keyframes, "", [&](std::string_view key, std::string_view value) {
      const objects::ObjectId kf = objects::ObjectId::from_raw(value);
      EXPECT_EQ(t.store.type_of(kf), objects::ObjectType::MeshDelta);
      EXPECT_FALSE(t.store.delta_summary(kf).base);
      EXPECT_EQ(t.store.delta_summary(kf).result, t.store.delta_summary(objects::ObjectId::from_raw(key)).result);
      ++seen;
      return true;
    });
    EXPECT_EQ(seen, before.keyframes);
  }
  GcReport g = gc(*repo_);
  EXPECT_EQ(g.objects_removed, 0u);
  FsckReport after = fsck(*repo_);
  EXPECT_TRUE(after.problems.empty());
  for (size_t k = 0; k < commits.size(); k += 7) {
    RestoreOptions o;
    o.source = commits[k].hex();
    o.staged = true;
    restore(*repo_, {"ship.obj"}, o);
    EXPECT_EQ(mesh_at("ship.obj"), mesh_of(boxship(int(2 * k)))) << k;
  }
}

// A repository from before keyframes were deltas holds snapshots as keyframes: they
// still rebuild their versions and pass fsck, a damaged one is reported, and gc rewrites
// them as deltas.
TEST_P(RepositoryFlow, SnapshotKeyframesFromOlderRepositoriesStillServeAndGcRewritesThem) {
  std::vector<objects::ObjectId> commits;
  for (int i = 0; i <= 6; i += 2) {
    put("ship.obj", boxship(i));
    if (i == 0) add(*repo_, {""});
    commits.push_back(commit("step " + std::to_string(i)));
  }
  objects::ObjectId delta;
  {
    RepoTransaction t(*repo_, true);
    delta = t.store.tree(t.store.commit(commits[2]).tree).entries.at(0).id;
    const core::Mesh mesh = mesh_of(boxship(4));
    const objects::ObjectId snap = t.store.put(objects::ObjectType::MeshSnapshot, objects::encode_snapshot(mesh));
    t.txn->put(Table::Keyframes, delta.raw(), snap.raw());
    t.commit();
  }
  FsckReport f = fsck(*repo_);
  EXPECT_TRUE(f.problems.empty()) << f.problems[0];
  EXPECT_EQ(f.keyframes, 1u);
  RestoreOptions o;
  o.source = commits[3].hex();
  o.staged = true;
  restore(*repo_, {"ship.obj"}, o);
  EXPECT_EQ(mesh_at("ship.obj"), mesh_of(boxship(6)));
  {
    // A keyframe that is not the mesh it claims to cache is reported.
    RepoTransaction t(*repo_, true);
    const objects::ObjectId wrong =
        t.store.put(objects::ObjectType::MeshSnapshot, objects::encode_snapshot(mesh_of(boxship(0))));
    const auto right = t.txn->get(Table::Keyframes, delta.raw());
    t.txn->put(Table::Keyframes, delta.raw(), wrong.raw());
    t.commit();
    EXPECT_FALSE(fsck(*repo_).problems.empty());
    RepoTransaction back(*repo_, true);
    back.txn->put(Table::Keyframes, delta.raw(), *right);
    back.commit();
  }
  repo_->config().set("core.keyframefloor", "0");
  repo_->config().set("core.keyframefactor", "1");
  repo_->apply_config();
  gc(*repo_);
  RepoTransaction t(*repo_, false);
  size_t snapshots = 0, deltas = 0;
  t.txn->scan(Table::Keyframes, "", [&](std::string_view, std::string_view value) {
    const auto type = t.store.type_of(objects::ObjectId::from_raw(value));
    snapshots += type == objects::ObjectType::MeshSnapshot;
    deltas += type == objects::ObjectType::MeshDelta;
    return true;
  });
  EXPECT_EQ(snapshots, 0u);
  EXPECT_GE(deltas, 1u);
  FsckReport after = fsck(*repo_);
  EXPECT_TRUE(after.problems.empty()) << after.problems[0];
  EXPECT_EQ(after.dangling, 0u);
}

INSTANTIATE_TEST_SUITE_P(Stores, RepositoryFlow, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "lmdb" : "memory"; });

}  // namespace
}  // namespace mvcs::vcs
