// Red team (issue 14): what a hostile peer sends is refused before it is stored, and what
// a hostile repository holds is reported, not obeyed. Trees nested past what any reader
// takes, names with control characters or spelling ".mvcs" in another case (item 10).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <tuple>

#include "objects/Commit.h"
#include "objects/ContentHash.h"
#include "objects/CorruptObject.h"
#include "objects/Tree.h"
#include "vcs/base/Error.h"
#include "vcs/ops/Fsck.h"
#include "vcs/remote/Fetch.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/store/FlatTree.h"
#include "tests/vcs/remote/FakeServer.h"
#include "tests/TestPath.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;
using objects::ObjectId;
using objects::ObjectType;
using Objects = std::vector<std::tuple<ObjectType, ObjectId, std::string>>;

class HostilePeer : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = test::fresh_test_path("hostile");
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static ObjectId add(Objects& objs, ObjectType type, std::string bytes) {
    ObjectId id = objects::hash_object(type, bytes);
    objs.emplace_back(type, id, std::move(bytes));
    return id;
  }
  static ObjectId add_tree(Objects& objs, const std::string& name, objects::EntryKind kind, const ObjectId& id) {
    objects::Tree t;
    t.entries.push_back({name, kind, false, id, id});
    return add(objs, ObjectType::Tree, objects::encode_tree(t));  // encode does not check names
  }
  // A history of one commit whose tree is `build`'s; returns the commit.
  static ObjectId add_commit(Objects& objs, const ObjectId& tree) {
    objects::Commit c;
    c.tree = tree;
    c.author = c.committer = {"Mallory", "m@example.com", 1700000000, 0};
    c.message = "hostile\n";
    return add(objs, ObjectType::Commit, objects::encode_commit(c));
  }
  // `levels` directories "d" deep, with one blob at the bottom.
  static ObjectId nested(Objects& objs, int levels) {
    ObjectId blob = add(objs, ObjectType::Blob, "x");
    ObjectId tree = add_tree(objs, "f", objects::EntryKind::Blob, blob);
    for (int i = 0; i < levels; ++i) tree = add_tree(objs, "d", objects::EntryKind::Tree, tree);
    return add_commit(objs, tree);
  }

  // Fetches `objs` from a fake server advertising `tip`; expects a refusal naming `why`
  // and the repository unchanged.
  void expect_fetch_refused(Repository& repo, const Objects& objs, const ObjectId& tip, const std::string& why) {
    Advertisement adv;
    adv.refs = {{"refs/heads/main", tip}};
    FetchSpec spec;
    spec.dst_prefix = "refs/remotes/evil/";
    FakeServer server(adv, raw_pack(objs));
    try {
      fetch_over(repo, server.channel(), spec);
      ADD_FAILURE() << "accepted; expected a refusal naming: " << why;
    } catch (const Error& e) {
      EXPECT_EQ(e.code(), ErrorCode::Refused) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
    RepoTransaction t(repo, false);
    EXPECT_FALSE(t.refs.resolve("refs/remotes/evil/main"));
    EXPECT_FALSE(t.store.has(tip));
  }
  // Stores `objs` as they are (as a hostile repository on disk would hold them) under refs/heads/evil.
  static void plant(Repository& repo, const Objects& objs, const ObjectId& tip) {
    RepoTransaction t(repo, true);
    for (const auto& [type, id, bytes] : objs) t.store.put_with_id(id, type, bytes);
    t.refs.set_detached("refs/heads/evil", tip);
    t.commit();
  }
  static std::string problems(const FsckReport& r) {
    std::string s;
    for (const auto& p : r.problems) s += p + "\n";
    return s;
  }

  fs::path root_;
};

TEST_F(HostilePeer, TreesNestedPastTheLimitAreRefusedByFetchFsckAndCheckout) {
  Repository repo = Repository::init(root_ / "victim");
  Objects deep;
  ObjectId tip = nested(deep, 3000);
  expect_fetch_refused(repo, deep, tip, "longer than 510 bytes");

  // The deepest tree every reader takes (254 directories and a file: 509 bytes) travels.
  Objects ok;
  ObjectId fine = nested(ok, 254);
  Advertisement adv;
  adv.refs = {{"refs/heads/main", fine}};
  FetchSpec spec;
  spec.dst_prefix = "refs/remotes/ok/";
  FakeServer server(adv, raw_pack(ok));
  fetch_over(repo, server.channel(), spec);
  {
    RepoTransaction t(repo, false);
    EXPECT_EQ(read_commit_files(t.store, fine).begin()->first.size(), 509u);
  }

  // Planted in the store as it is: fsck reports it and reading it is a clear refusal.
  plant(repo, deep, tip);
  FsckReport r = fsck(repo);
  EXPECT_NE(problems(r).find("longer than 510 bytes"), std::string::npos) << problems(r);
  RepoTransaction t(repo, false);
  EXPECT_THROW(read_commit_files(t.store, tip), objects::CorruptObject);
}

TEST_F(HostilePeer, NamesWithControlCharactersOrAnotherCaseOfMvcsAreRefused) {
  Repository repo = Repository::init(root_ / "victim");
  for (std::string name : {std::string("new\nline.obj"), std::string("tab\t"), std::string("del\x7f"),
                           std::string(".MVCS"), std::string(".Mvcs"), std::string(".mvcS")}) {
    Objects objs;
    ObjectId blob = add(objs, ObjectType::Blob, "#!/bin/sh\ntouch pwned\n");
    ObjectId tree = name.front() == '.'
                        ? add_tree(objs, name, objects::EntryKind::Tree,
                                   add_tree(objs, "hooks", objects::EntryKind::Tree,
                                            add_tree(objs, "post-checkout", objects::EntryKind::Blob, blob)))
                        : add_tree(objs, name, objects::EntryKind::Blob, blob);
    ObjectId tip = add_commit(objs, tree);
    expect_fetch_refused(repo, objs, tip, "unsafe entry name");
    EXPECT_FALSE(objects::valid_entry_name(name));
  }
  for (std::string name : {".mvcsignore", "mvcs", ".mvc", "\xc3\xa9t\xc3\xa9.obj", "a b", "~x"})
    EXPECT_TRUE(objects::valid_entry_name(name)) << name;
  EXPECT_TRUE(fsck(repo).problems.empty());
}

}  // namespace
}  // namespace mvcs::vcs
