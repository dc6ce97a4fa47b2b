// Reflogs in the store (vcs/store/RefLog.h), on both stores: entries in git's line form,
// appended by Refs in the transaction that moves the ref, renamed, dropped and removed.
#include <gtest/gtest.h>

#include <zstd.h>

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

// gc packs every log's entries into one compressed record (RefLog::pack): reads see the
// same logs, appends go on after them, and the edits that remove entries unpack first.
TEST_P(RefLogTest, PackedEntriesReadAsBeforeAndStillEdit) {
  auto txn = repo_->begin(true);
  RefLog log(*txn);
  for (int i = 0; i < 40; ++i) {
    RefLogEntry e{i ? std::optional(id_of(std::to_string(i - 1))) : std::nullopt, id_of(std::to_string(i)), kWho,
                  "commit: step " + std::to_string(i)};
    log.append("HEAD", e);
    log.append("refs/heads/main", e);
  }
  log.append("refs/heads/ab", {std::nullopt, id_of("x"), kWho, "other"});
  const auto head = log.read("HEAD"), main = log.read("refs/heads/main"), ab = log.read("refs/heads/ab");
  const auto names = log.names();

  EXPECT_EQ(log.pack(19), 81u);
  size_t records = 0;
  txn->scan(Table::RefLogs, "", [&](std::string_view, std::string_view) {
    ++records;
    return true;
  });
  EXPECT_EQ(records, 4u) << "three counters and the packed entries";
  EXPECT_EQ(log.read("HEAD"), head);
  EXPECT_EQ(log.read("refs/heads/main"), main);
  EXPECT_EQ(log.names(), names);
  size_t visited = 0;
  log.for_each([&](std::string_view ref, size_t n, const std::optional<RefLogEntry>& e, std::string_view) {
    EXPECT_TRUE(e.has_value());
    if (ref == "HEAD") EXPECT_EQ(*e, head.at(n));
    ++visited;
    return true;
  });
  EXPECT_EQ(visited, 81u);

  // Appends after packing are newer; a second pack takes them in too.
  log.append("HEAD", {id_of("39"), id_of("40"), kWho, "commit: after gc"});
  EXPECT_EQ(log.read("HEAD").at(0).message, "commit: after gc");
  EXPECT_EQ(log.read("HEAD").at(1), head.at(0));
  EXPECT_EQ(log.pack(19), 82u);
  EXPECT_EQ(log.read("HEAD").size(), 41u);

  EXPECT_EQ(log.drop("HEAD", [](size_t n, const RefLogEntry&) { return n == 0; }), 1u);
  EXPECT_EQ(log.read("HEAD"), head);
  log.rename("refs/heads/ab", "refs/heads/b");
  EXPECT_EQ(log.read("refs/heads/b"), ab);
  EXPECT_FALSE(log.exists("refs/heads/ab"));
  log.pack(19);
  log.remove("refs/heads/main");
  EXPECT_TRUE(log.read("refs/heads/main").empty());
  EXPECT_EQ(log.read("HEAD"), head);
  EXPECT_EQ(log.names(), (std::vector<std::string>{"HEAD", "refs/heads/b"}));

  // A packed record that does not inflate is an error naming it, never an empty log.
  log.pack(19);
  txn->put(Table::RefLogs, std::string(1, '\x01'), std::string("\x01garbage"));
  try {
    log.read("HEAD");
    ADD_FAILURE() << "a damaged packed record was read";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::BadInput);
    EXPECT_NE(std::string(e.what()).find("packed reflog"), std::string::npos) << e.what();
  }
}

// docs/format.md, "Reflogs": the packed record's bytes, spelled out from the spec.
TEST_P(RefLogTest, PackedEntriesBytesAreFrozen) {
  auto txn = repo_->begin(true);
  RefLog log(*txn);
  const objects::Signature who{"A", "a@b", 5, 0};
  log.append("HEAD", {std::nullopt, id_of("hello"), who, "commit (initial): x"});
  log.append("refs/heads/main", {std::nullopt, id_of("hello"), who, "commit (initial): x"});
  EXPECT_EQ(log.pack(19), 2u);
  auto v = txn->get(Table::RefLogs, std::string(1, '\x01'));
  ASSERT_TRUE(v);
  ASSERT_EQ((*v)[0], '\x01');
  std::string inflated(ZSTD_getFrameContentSize(v->data() + 1, v->size() - 1), '\0');
  ASSERT_EQ(ZSTD_decompress(inflated.data(), inflated.size(), v->data() + 1, v->size() - 1), inflated.size());
  // id_of("hello") is the blob "hello": docs/format.md's example id.
  const std::string line = std::string(64, '0') + " 126390d95696a34c5198cace31e370cb9fd14442e4607f17ed2e257f8480b7c7" +
                           " A <a@b> 5 +0000\tcommit (initial): x";
  ASSERT_EQ(line.size(), 165u);  // varint a5 01
  const std::string zeros(16, '0');
  EXPECT_EQ(inflated, std::string("\x02") + "\x15HEAD\x01" + zeros + "\xa5\x01" + line + "\x20refs/heads/main\x01" +
                          zeros + "\xa5\x01" + line);
}

INSTANTIATE_TEST_SUITE_P(Stores, RefLogTest, ::testing::Bool());

}  // namespace
}  // namespace mvcs::vcs
