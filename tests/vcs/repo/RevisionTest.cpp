// Revisions (vcs/repo/Revision.h): git's NAME@{N} from the reflog, alone and with the
// ancestry suffixes, and its errors.
#include <gtest/gtest.h>

#include "objects/Commit.h"
#include "tests/vcs/StoreTest.h"
#include "vcs/base/Error.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Revision.h"
#include "vcs/store/FlatTree.h"

namespace mvcs::vcs {
namespace {
using objects::ObjectId;

const objects::Signature kWho{"A U Thor", "author@example.com", 1700000000, 0};

class RevisionTest : public StoreTest {
 protected:
  void SetUp() override {
    StoreTest::SetUp();
    repo_->set_ref_mover(kWho);
    RepoTransaction t(*repo_, true);
    std::optional<ObjectId> parent;
    for (int i = 0; i < 4; ++i) {  // c0 <- c1 <- c2 <- c3 on main, one log entry each
      objects::Commit c;
      c.tree = write_flat_tree(t.store, {});
      if (parent) c.parents = {*parent};
      c.author = c.committer = kWho;
      c.message = "c" + std::to_string(i) + "\n";
      ObjectId id = t.store.put(objects::ObjectType::Commit, objects::encode_commit(c));
      t.refs.update_head(id, parent, "commit: c" + std::to_string(i));
      ids.push_back(id);
      parent = id;
    }
    t.refs.update_head(ids[1], ids[3], "reset: moving to HEAD~2");  // a bad reset
    t.refs.update("refs/heads/side", ids[2], std::nullopt, "branch: Created from main~1");
    t.commit();
  }
  ObjectId rev(const std::string& r) {
    RepoTransaction t(*repo_, false);
    return resolve_commit(t.store, t.refs, r);
  }
  std::string error_of(const std::string& r) {
    try {
      rev(r);
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::BadRevision) << e.what();
      return e.what();
    }
    ADD_FAILURE() << r << " resolved";
    return "";
  }
  std::vector<ObjectId> ids;
};

TEST_P(RevisionTest, ReflogEntriesNameThePastValues) {
  EXPECT_EQ(rev("HEAD@{0}"), ids[1]);
  EXPECT_EQ(rev("HEAD@{1}"), ids[3]);  // before the reset: what `reset --hard HEAD@{1}` restores
  EXPECT_EQ(rev("HEAD@{4}"), ids[0]);
  EXPECT_EQ(rev("@{1}"), ids[3]);  // the current branch's log
  EXPECT_EQ(rev("main@{1}"), ids[3]);
  EXPECT_EQ(rev("refs/heads/main@{2}"), ids[2]);
  EXPECT_EQ(rev("side@{0}"), ids[2]);
  // Composable with the ancestry suffixes, as git's.
  EXPECT_EQ(rev("HEAD@{1}~2"), ids[1]);
  EXPECT_EQ(rev("HEAD@{1}^"), ids[2]);
  EXPECT_EQ(rev("main@{1}~1^"), ids[1]);
}

TEST_P(RevisionTest, EntriesBeyondTheLogAndBadFormsAreErrors) {
  EXPECT_EQ(error_of("HEAD@{5}"), "log for 'HEAD' only has 5 entries");
  EXPECT_EQ(error_of("side@{1}"), "log for 'side' only has 1 entries");
  EXPECT_EQ(error_of("HEAD@{9}~1"), "log for 'HEAD' only has 5 entries");
  EXPECT_EQ(error_of("nosuch@{0}"), "unknown revision 'nosuch@{0}'");
  EXPECT_NE(error_of("HEAD@{yesterday}").find("only NAME@{N}"), std::string::npos);
  EXPECT_NE(error_of("HEAD@{1"), "");
  // The oldest entry's old value is one more back when the ref existed before its log.
  {
    RepoTransaction t(*repo_, true);
    t.refs.update("refs/heads/side", ids[3], ids[2], "reset: moving to main@{1}");
    RefLog(*t.txn).drop("refs/heads/side", [](size_t n, const RefLogEntry&) { return n == 1; });
    t.commit();
  }
  EXPECT_EQ(rev("side@{0}"), ids[3]);
  EXPECT_EQ(rev("side@{1}"), ids[2]);
  EXPECT_EQ(error_of("side@{2}"), "log for 'side' only has 1 entries");
}

INSTANTIATE_TEST_SUITE_P(Stores, RevisionTest, ::testing::Bool());

}  // namespace
}  // namespace mvcs::vcs
