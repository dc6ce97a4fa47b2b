// Reflogs in the store (vcs/store/RefLog.h), on both stores: entries in git's line form,
// appended by Refs in the transaction that moves the ref, renamed, dropped and removed.
#include <gtest/gtest.h>

#include "objects/ContentHash.h"
#include "tests/vcs/StoreTest.h"
#include "vcs/base/Error.h"
#include "vcs/store/RefLog.h"
#include "vcs/store/Refs.h"

namespace mvcs::vcs {
namespace {
using objects::ObjectId;

ObjectId id_of(const std::string& s) { return objects::hash_object(objects::ObjectType::Blob, s); }

const objects::Signature kWho{"A U Thor", "author@example.com", 1700000000, 60};

class RefLogTest : public StoreTest {};

TEST(RefLogLine, RoundTripsGitsLineForm) {
  RefLogEntry e{std::nullopt, id_of("a"), kWho, "commit (initial): first"};
  std::string line = format_ref_log_line(e);
  EXPECT_EQ(line, std::string(64, '0') + " " + id_of("a").hex() + " A U Thor <author@example.com> 1700000000 +0100\t"
                                                                  "commit (initial): first");
  EXPECT_EQ(parse_ref_log_line(line), e);
  RefLogEntry west{id_of("a"), id_of("b"), {"", "", 5, -330}, "reset: moving to HEAD~1"};
  EXPECT_EQ(parse_ref_log_line(format_ref_log_line(west)), west);
  // A newline in a reason cannot split the entry.
  RefLogEntry multi{id_of("a"), id_of("b"), kWho, "commit: a\nb"};
  EXPECT_EQ(parse_ref_log_line(format_ref_log_line(multi)).message, "commit: a b");
  EXPECT_THROW(parse_ref_log_line("not a reflog line"), Error);
  EXPECT_THROW(parse_ref_log_line(std::string(64, '0') + " " + std::string(64, 'z') + " x <y> 1 +0000\tm"), Error);
}

TEST(RefLogNames, LoggedRefsAreGits) {
  EXPECT_TRUE(ref_is_logged("HEAD"));
  EXPECT_TRUE(ref_is_logged("refs/heads/main"));
  EXPECT_TRUE(ref_is_logged("refs/remotes/origin/main"));
  EXPECT_FALSE(ref_is_logged("refs/tags/v1"));
  EXPECT_FALSE(ref_is_logged("refs/stash"));
  EXPECT_EQ(reflog_subject("Add a leg\n\nbody\n"), "Add a leg");
}

TEST_P(RefLogTest, AppendReadRenameDropRemove) {
  {
    auto txn = repo_->begin(true);
    RefLog log(*txn);
    EXPECT_TRUE(log.read("refs/heads/a").empty());
    for (int i = 0; i < 3; ++i)
      log.append("refs/heads/a", {i ? std::optional(id_of(std::to_string(i - 1))) : std::nullopt, id_of(std::to_string(i)),
                                  kWho, "step " + std::to_string(i)});
    log.append("refs/heads/ab", {std::nullopt, id_of("x"), kWho, "other"});  // a name the first prefixes
    txn->commit();
  }
  auto txn = repo_->begin(true);
  RefLog log(*txn);
  auto a = log.read("refs/heads/a");
  ASSERT_EQ(a.size(), 3u);
  EXPECT_EQ(a[0].message, "step 2");  // newest first
  EXPECT_EQ(a[2].message, "step 0");
  EXPECT_EQ(log.names(), (std::vector<std::string>{"refs/heads/a", "refs/heads/ab"}));
  size_t visited = 0;
  log.for_each([&](std::string_view, size_t, const std::optional<RefLogEntry>& e, std::string_view) {
    EXPECT_TRUE(e.has_value());
    ++visited;
    return true;
  });
  EXPECT_EQ(visited, 4u);

  log.rename("refs/heads/a", "refs/heads/b");
  EXPECT_FALSE(log.exists("refs/heads/a"));
  EXPECT_EQ(log.read("refs/heads/b"), a);
  log.append("refs/heads/b", {id_of("2"), id_of("3"), kWho, "after the rename"});
  EXPECT_EQ(log.read("refs/heads/b").at(0).message, "after the rename");

  EXPECT_EQ(log.drop("refs/heads/b", [](size_t n, const RefLogEntry&) { return n == 1; }), 1u);
  auto b = log.read("refs/heads/b");
  ASSERT_EQ(b.size(), 3u);
  EXPECT_EQ(b[0].message, "after the rename");
  EXPECT_EQ(b[1].message, "step 1");
  EXPECT_EQ(log.drop("refs/heads/b", [](size_t, const RefLogEntry&) { return true; }), 3u);
  EXPECT_FALSE(log.exists("refs/heads/b"));  // an emptied log is gone
  log.remove("refs/heads/ab");
  EXPECT_TRUE(log.names().empty());
}

TEST_P(RefLogTest, RefsLogEveryMoveInTheSameTransaction) {
  {
    auto txn = repo_->begin(true);
    Refs refs(*txn, &kWho);
    refs.update_head(id_of("1"), std::nullopt, "commit (initial): one");
    refs.update_head(id_of("2"), id_of("1"), "commit: two");
    refs.update("refs/heads/side", id_of("1"), std::nullopt, "branch: Created from main~1");
    refs.update("refs/tags/v1", id_of("1"), std::nullopt, "tags are not logged");
    txn->commit();
  }
  {
    auto txn = repo_->begin(false);
    Refs refs(*txn);
    auto head = refs.log("HEAD"), main = refs.log("refs/heads/main");
    ASSERT_EQ(head.size(), 2u);
    EXPECT_EQ(head, main);  // HEAD's branch moved: both logs
    EXPECT_EQ(head[0].old_id, id_of("1"));
    EXPECT_EQ(head[0].new_id, id_of("2"));
    EXPECT_EQ(head[0].who, kWho);
    EXPECT_EQ(head[1].message, "commit (initial): one");
    EXPECT_FALSE(head[1].old_id);
    EXPECT_EQ(refs.log("refs/heads/side").size(), 1u);
    EXPECT_TRUE(refs.log("refs/tags/v1").empty());
  }
  {
    // A transaction that is not committed leaves no entry; one without a mover logs nothing.
    auto txn = repo_->begin(true);
    Refs(*txn, &kWho).update_head(id_of("3"), id_of("2"), "commit: lost");
  }
  {
    auto txn = repo_->begin(true);
    Refs(*txn).update_head(id_of("3"), id_of("2"), "unlogged");
    txn->commit();
  }
  auto txn = repo_->begin(true);
  Refs refs(*txn, &kWho);
  EXPECT_EQ(refs.log("HEAD").size(), 2u);
  // Switching logs HEAD only; a detached HEAD's moves are HEAD's alone.
  refs.set_symbolic("HEAD", "refs/heads/side", "checkout: moving from main to side");
  refs.set_detached("HEAD", id_of("2"), "checkout: moving from side to main~1");
  refs.update_head(id_of("4"), id_of("2"), "commit: detached");
  auto head = refs.log("HEAD");
  ASSERT_EQ(head.size(), 5u);
  EXPECT_EQ(head[2].old_id, id_of("3"));
  EXPECT_EQ(head[2].new_id, id_of("1"));
  EXPECT_EQ(head[0].message, "commit: detached");
  EXPECT_EQ(refs.log("refs/heads/side").size(), 1u);
  // Renaming moves the log and appends to it (and to HEAD's when HEAD is on it).
  refs.set_symbolic("HEAD", "refs/heads/side", "checkout: moving from 4 to side");
  refs.rename("refs/heads/side", "refs/heads/feature", std::nullopt, "Branch: renamed refs/heads/side to refs/heads/feature");
  EXPECT_EQ(refs.head_branch(), "refs/heads/feature");
  EXPECT_TRUE(refs.log("refs/heads/side").empty());
  auto feature = refs.log("refs/heads/feature");
  ASSERT_EQ(feature.size(), 2u);
  EXPECT_EQ(feature[0].message, "Branch: renamed refs/heads/side to refs/heads/feature");
  EXPECT_EQ(refs.log("HEAD").at(0).message, feature[0].message);
  // Deleting a branch deletes its log.
  refs.remove("refs/heads/main", std::nullopt);
  EXPECT_TRUE(refs.log("refs/heads/main").empty());
  EXPECT_FALSE(RefLog(*txn).exists("refs/heads/main"));
}

INSTANTIATE_TEST_SUITE_P(Stores, RefLogTest, ::testing::Bool());

}  // namespace
}  // namespace mvcs::vcs
