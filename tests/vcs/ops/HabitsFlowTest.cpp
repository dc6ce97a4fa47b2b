// The library side of reset, mv, amend, revert and stash, on the LMDB store and on the
// in-memory store alike, with boxship snapshots; every failure leaves fsck clean.
#include <gtest/gtest.h>

#include <filesystem>

#include "vcs/ops/Add.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Fsck.h"
#include "vcs/history/Log.h"
#include "vcs/ops/Move.h"
#include "vcs/repo/Repository.h"
#include "vcs/ops/Reset.h"
#include "vcs/ops/Revert.h"
#include "vcs/ops/Stash.h"
#include "vcs/ops/Status.h"
#include "tests/SharedData.h"
#include "tests/vcs/StoreTest.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

class HabitsFlow : public StoreTest {
 protected:
  objects::Signature who() { return {"Tester", "t@example.com", 1700000000, 0}; }
  objects::ObjectId commit_step(int step, const std::string& path = "ship.obj") {
    put(path, step);
    add(*repo_, {path});
    CommitOptions o;
    o.message = "step " + std::to_string(step);
    o.author = o.committer = who();
    return create_commit(*repo_, o).id;
  }
  void put(const std::string& path, int step) {
    fs::create_directories((work_ / path).parent_path());
    fs::copy_file(test::boxship(step), work_ / path, fs::copy_options::overwrite_existing);
  }
  bool same_as(const std::string& path, int step) { return test::load_mesh(work_ / path) == test::load_mesh(test::boxship(step)); }
  void expect_sound() {
    FsckReport r = fsck(*repo_);
    EXPECT_TRUE(r.problems.empty()) << (r.problems.empty() ? "" : r.problems[0]);
  }
};

TEST_P(HabitsFlow, ResetModesAndPaths) {
  auto a = commit_step(10), b = commit_step(60);
  ResetResult r = reset(*repo_, a.hex(), ResetMode::Soft);
  EXPECT_EQ(r.previous, b);
  EXPECT_EQ(status(*repo_).staged.size(), 1u);
  EXPECT_TRUE(same_as("ship.obj", 60));
  reset(*repo_, a.hex(), ResetMode::Mixed);
  Status s = status(*repo_);
  EXPECT_TRUE(s.staged.empty());
  EXPECT_EQ(s.unstaged.size(), 1u);
  r = reset(*repo_, b.hex(), ResetMode::Hard);
  EXPECT_EQ(r.files_written, 1u);
  EXPECT_TRUE(same_as("ship.obj", 60));
  EXPECT_TRUE(status(*repo_).clean());
  put("ship.obj", 100);
  add(*repo_, {"ship.obj"});
  reset_paths(*repo_, std::nullopt, {"ship.obj"});
  EXPECT_TRUE(status(*repo_).staged.empty());
  EXPECT_THROW(reset(*repo_, "nosuch", ResetMode::Hard), Error);
  expect_sound();
}

TEST_P(HabitsFlow, MoveKeepsTheStoredObjectAndAmendKeepsTheParent) {
  auto a = commit_step(10);
  commit_step(60);
  auto moves = move(*repo_, "ship.obj", "models/boat.obj");
  ASSERT_EQ(moves.size(), 1u);
  Status s = status(*repo_);
  EXPECT_TRUE(s.unstaged.empty());
  EXPECT_TRUE(s.untracked.empty());
  CommitOptions o;
  o.message = "moved";
  o.author = o.committer = who();
  create_commit(*repo_, o);
  CommitOptions amend;
  amend.amend = true;
  amend.message = "moved, amended";
  amend.author = amend.committer = who();
  CommitResult r = create_commit(*repo_, amend);
  LogOptions lo;
  auto log_entries = log(*repo_, lo);
  ASSERT_EQ(log_entries.size(), 3u);
  EXPECT_EQ(log_entries[0].id, r.id);
  EXPECT_EQ(log_entries[0].commit.message, "moved, amended\n");
  lo.paths = {"models/boat.obj"};
  lo.follow = true;
  auto followed = log(*repo_, lo);
  ASSERT_EQ(followed.size(), 3u);
  EXPECT_EQ(followed.back().id, a);
  try {
    move(*repo_, "nope.obj", "x.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotFound);
  }
  expect_sound();
}

TEST_P(HabitsFlow, RevertAndStash) {
  commit_step(10);
  auto b = commit_step(60);
  RevertOptions ro;
  ro.author = ro.committer = who();
  RevertResult rv = revert(*repo_, b.hex(), ro);
  ASSERT_FALSE(rv.commit.nothing_to_commit);
  EXPECT_TRUE(same_as("ship.obj", 10));
  // Reverting it again changes nothing: HEAD already lacks it.
  EXPECT_TRUE(revert(*repo_, b.hex(), ro).commit.nothing_to_commit);

  put("ship.obj", 200);
  StashPushResult p = stash_push(*repo_, std::string("hull"), who());
  ASSERT_FALSE(p.nothing);
  EXPECT_TRUE(same_as("ship.obj", 10));
  ASSERT_EQ(stash_list(*repo_).size(), 1u);
  EXPECT_EQ(stash_list(*repo_)[0].message, "On main: hull");
  put("ship.obj", 250);
  try {
    stash_apply(*repo_, 0, true);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Conflict);
  }
  EXPECT_TRUE(same_as("ship.obj", 250));
  expect_sound();
  reset(*repo_, "HEAD", ResetMode::Hard);
  stash_apply(*repo_, 0, true);
  EXPECT_TRUE(same_as("ship.obj", 200));
  EXPECT_TRUE(stash_list(*repo_).empty());
  expect_sound();
}

INSTANTIATE_TEST_SUITE_P(Stores, HabitsFlow, ::testing::Values(true, false),
                         [](const auto& info) { return info.param ? "Lmdb" : "Memory"; });

}  // namespace
}  // namespace mvcs::vcs
