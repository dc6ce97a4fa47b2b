// Blame over the boxship workflow: every changing snapshot of the 307 committed one by
// one to one path; each face's commit must be the one that first added that exact face
// after its last removal, found here by brute force over the snapshots themselves.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "objects/MeshRecords.h"
#include "vcs/ops/Add.h"
#include "vcs/history/Blame.h"
#include "vcs/pictures/BlameImage.h"
#include "vcs/ops/CreateCommit.h"
#include "vcs/base/Error.h"
#include "vcs/repo/Repository.h"
#include "tests/SharedData.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

struct KeyLess {
  bool operator()(const objects::RecordKey& a, const objects::RecordKey& b) const {
    return a.high != b.high ? a.high < b.high : a.low < b.low;
  }
};
using KeySet = std::set<objects::RecordKey, KeyLess>;

class BoxshipBlame : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    work_ = new fs::path(fs::temp_directory_path() / ("mvcs-blame-" + std::to_string(::getpid())));
    fs::remove_all(*work_);
    fs::create_directories(*work_);
    repo_ = new Repository(Repository::in_memory(*work_));
    committed_ = new std::vector<std::pair<int, objects::ObjectId>>();
    for (int step = 0; step <= 306; ++step) {
      fs::copy_file(test::boxship(step), *work_ / "ship.obj", fs::copy_options::overwrite_existing);
      CommitOptions o;
      o.message = "step " + std::to_string(step);
      o.author = o.committer = {"Tester", "t@example.com", 1700000000 + step, 0};
      o.all = step > 0;
      if (step == 0) {
        RepositoryAdd();
      }
      CommitResult r = create_commit(*repo_, o);
      if (!r.nothing_to_commit) committed_->emplace_back(step, r.id);
    }
  }
  static void RepositoryAdd();
  static void TearDownTestSuite() {
    delete repo_;
    fs::remove_all(*work_);
    delete work_;
    delete committed_;
  }

  static fs::path* work_;
  static Repository* repo_;
  static std::vector<std::pair<int, objects::ObjectId>>* committed_;  // (snapshot, commit)
};
fs::path* BoxshipBlame::work_ = nullptr;
Repository* BoxshipBlame::repo_ = nullptr;
std::vector<std::pair<int, objects::ObjectId>>* BoxshipBlame::committed_ = nullptr;

void BoxshipBlame::RepositoryAdd() { add(*repo_, {"ship.obj"}); }

TEST_F(BoxshipBlame, FacesOlderRevisionsColoursAndErrors) {
  {
  SCOPED_TRACE("each face is owned by the commit that last added it exactly");
  ASSERT_GT(committed_->size(), 200u);  // most of the 307 snapshots change the mesh
  Blame b = blame(*repo_, "ship.obj");
  EXPECT_EQ(b.history_steps, committed_->size());
  core::Mesh last = test::load_mesh(test::boxship(committed_->back().first));
  ASSERT_EQ(b.face_commit.size(), last.face_count());
  EXPECT_EQ(*b.mesh, last);

  // Brute force: the face keys present in each committed snapshot.
  std::vector<KeySet> present;
  for (const auto& [step, id] : *committed_) {
    auto keys = objects::face_keys(test::load_mesh(test::boxship(step)));
    present.emplace_back(keys.begin(), keys.end());
  }
  auto keys = objects::face_keys(last);
  std::set<size_t> owners;
  for (size_t f = 0; f < keys.size(); ++f) {
    size_t j = present.size() - 1;
    while (j > 0 && present[j - 1].count(keys[f])) --j;
    ASSERT_EQ(b.commits[b.face_commit[f]].id, (*committed_)[j].second) << "face " << f;
    owners.insert(j);
  }
  EXPECT_EQ(b.commits.size(), owners.size());
  size_t total = 0;
  for (size_t i = 0; i < b.commits.size(); ++i) {
    total += b.commits[i].faces;
    if (i) {
      EXPECT_LT(b.commits[i - 1].step, b.commits[i].step);  // oldest first
    }
    for (int a = 0; a < 3; ++a) EXPECT_LE(b.commits[i].box.lo[a], b.commits[i].box.hi[a]);
  }
  EXPECT_EQ(total, last.face_count());
  EXPECT_GT(b.commits.size(), 3u) << "a 307-step workflow has faces from many commits";
  }
  {
  SCOPED_TRACE("an older revision blames its own version");
  size_t k = committed_->size() / 2;
  Blame b = blame(*repo_, "ship.obj", (*committed_)[k].second.hex());
  EXPECT_EQ(b.revision, (*committed_)[k].second);
  EXPECT_EQ(b.history_steps, k + 1);
  EXPECT_EQ(*b.mesh, test::load_mesh(test::boxship((*committed_)[k].first)));
  for (const auto& c : b.commits) EXPECT_LE(c.step, k);
  }
  {
  SCOPED_TRACE("colours follow age, the legend bins many commits");
  Blame b = blame(*repo_, "ship.obj");
  BlameColors few = blame_colors(b, b.commits.size());
  EXPECT_EQ(few.legend.size(), b.commits.size());
  ASSERT_EQ(few.face_colors.size(), b.face_commit.size());
  BlameColors binned = blame_colors(b, 5);
  EXPECT_EQ(binned.legend.size(), 5u);
  // Every face colour is a legend colour, so the legend reads true.
  for (const auto& c : binned.face_colors) {
    bool found = false;
    for (const auto& e : binned.legend) found = found || e.color == c;
    ASSERT_TRUE(found);
  }
  EXPECT_FALSE(binned.legend.front().color == binned.legend.back().color);
  }
  {
  SCOPED_TRACE("unknown paths and revisions are errors");
  try {
    blame(*repo_, "nope.obj");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotFound);
  }
  try {
    blame(*repo_, "ship.obj", "nosuch");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::BadRevision);
  }
  }
}

}  // namespace
}  // namespace mvcs::vcs
