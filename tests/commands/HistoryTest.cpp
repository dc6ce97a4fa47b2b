// End-to-end history: the 14 versions of prusa-i3_x-carriage committed one by one to one
// path, then log (all its forms), show, revisions, path checkout of old versions, fsck
// and gc, through the real CLI.
#include <gtest/gtest.h>

#include <functional>
#include <regex>

#include "tests/commands/CliHarness.h"
#include "vcs/repo/Repository.h"

namespace mvcs::test {
namespace {

constexpr int kVersions = 14;

fs::path version_file(int v) {
  char name[16];
  std::snprintf(name, sizeof name, "%04d.obj", v);
  return shared_data("histories/prusa-i3_x-carriage") / name;
}

bool is_hex_id(const std::string& s) { return std::regex_match(s, std::regex("[0-9a-f]{64}")); }

class HistoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    for (int v = 1; v <= kVersions; ++v) {
      h.copy_in(version_file(v), "part.obj");
      CliResult add = h.run({"add", "part.obj"});
      ASSERT_EQ(add.exit, 0) << add.describe();
      CliResult c = h.run({"commit", "-q", "-m", "v" + std::to_string(v)});
      ASSERT_EQ(c.exit, 0) << c.describe();
    }
    ids = h.commit_ids();
    ASSERT_EQ(ids.size(), size_t(kVersions));
  }

  // The id of the commit holding version v (ids are newest first).
  const std::string& id_of(int v) const { return ids[size_t(kVersions - v)]; }

  // `log -n 1 --json REV`'s id, or "" when REV does not resolve.
  std::string resolve(const std::string& rev) {
    CliResult r = h.run({"log", "--json", "-n", "1", rev});
    if (r.exit != 0) return "";
    Json j = Json::parse(r.out);
    return j.size() == 1 ? j.at(0).at("id").get<std::string>() : "";
  }

  // Checks out version v's part.obj from `rev` and compares it exactly with the original.
  void expect_version(const std::string& rev, int v) {
    SCOPED_TRACE("version " + std::to_string(v) + " from " + rev);
    h.remove("part.obj");
    CliResult co = h.run({"checkout", rev, "--", "part.obj"});
    ASSERT_EQ(co.exit, 0) << co.describe();
    ASSERT_TRUE(h.exists("part.obj"));
    CliResult eq = h.mesh_equal(version_file(v), h.path("part.obj"), true);
    EXPECT_EQ(eq.exit, 0) << eq.describe();
  }

  CliHarness h;
  std::vector<std::string> ids;  // newest first
};

TEST_F(HistoryTest, LogOnelineHasOneLinePerCommit) {
  CliResult r = h.must({"log", "--oneline"});
  auto lines = split_lines(r.out);
  ASSERT_EQ(lines.size(), size_t(kVersions)) << r.out;
  for (int i = 0; i < kVersions; ++i) {
    SCOPED_TRACE(lines[size_t(i)]);
    // "<short id>[ (decorations)] <subject>", newest first.
    EXPECT_EQ(lines[size_t(i)].substr(0, 7), ids[size_t(i)].substr(0, 7));
    std::string subject = " v" + std::to_string(kVersions - i);
    EXPECT_TRUE(lines[size_t(i)].size() >= subject.size() &&
                lines[size_t(i)].compare(lines[size_t(i)].size() - subject.size(), subject.size(), subject) == 0);
  }
  EXPECT_TRUE(contains(lines[0], "HEAD -> main")) << lines[0];
  // A path limit that every commit touches keeps all of them.
  auto path_lines = split_lines(h.must({"log", "--oneline", "--", "part.obj"}).out);
  EXPECT_EQ(path_lines.size(), size_t(kVersions));
}

TEST_F(HistoryTest, LogMaxCount) {
  auto oneline = split_lines(h.must({"log", "--oneline", "-n", "3"}).out);
  ASSERT_EQ(oneline.size(), 3u);
  EXPECT_EQ(oneline[2].substr(0, 7), ids[2].substr(0, 7));
  CliResult full = h.must({"log", "-n", "3"});
  size_t commits = 0;
  for (const auto& l : split_lines(full.out))
    if (l.rfind("commit ", 0) == 0) ++commits;
  EXPECT_EQ(commits, 3u) << full.out;
  EXPECT_TRUE(contains(full.out, "commit " + ids[0]));
  EXPECT_TRUE(contains(full.out, "Author: " + std::string(kAuthorName) + " <" + kAuthorEmail + ">"));
  EXPECT_FALSE(contains(full.out, ids[3])) << "-n 3 showed a 4th commit";
  Json j = h.log_json({"-n", "3"});
  EXPECT_EQ(j.size(), 3u);
  EXPECT_EQ(h.log_json({"-n", "100"}).size(), size_t(kVersions));
}

TEST_F(HistoryTest, LogStatCountsFaces) {
  CliResult r = h.must({"log", "--stat"});
  EXPECT_TRUE(contains(r.out, "faces replaced or added")) << r.out;
  EXPECT_TRUE(contains(r.out, "part.obj")) << r.out;
  EXPECT_TRUE(contains(r.out, "(new file)")) << "the root commit adds part.obj";
  CliResult one = h.must({"log", "--oneline", "--stat", "-n", "1"});
  EXPECT_TRUE(contains(one.out, "1 file changed")) << one.out;
}

TEST_F(HistoryTest, LogJsonParses) {
  CliResult r = h.must({"log", "--json"});
  ASSERT_FALSE(r.out.empty());
  EXPECT_EQ(r.out.front(), '[');
  std::regex id_field("\"id\":");
  size_t n = size_t(std::distance(std::sregex_iterator(r.out.begin(), r.out.end(), id_field), std::sregex_iterator()));
  EXPECT_EQ(n, size_t(kVersions)) << "expected one \"id\" field per commit";
  Json log = Json::parse(r.out);
  ASSERT_TRUE(log.is_array());
  ASSERT_EQ(log.size(), size_t(kVersions));
  for (size_t i = 0; i < log.size(); ++i) {
    const Json& c = log.at(i);
    SCOPED_TRACE(i);
    EXPECT_TRUE(is_hex_id(c.at("id").get<std::string>()));
    EXPECT_TRUE(is_hex_id(c.at("tree").get<std::string>()));
    EXPECT_EQ(c.at("message").get<std::string>(), "v" + std::to_string(kVersions - int(i)) + "\n");
    EXPECT_EQ(c.at("author").at("name").get<std::string>(), kAuthorName);
    EXPECT_EQ(c.at("author").at("time").dump(), "1700000000");
    if (i + 1 < log.size()) {
      ASSERT_EQ(c.at("parents").size(), 1u);
      EXPECT_EQ(c.at("parents").at(0).get<std::string>(), log.at(i + 1).at("id").get<std::string>());
    } else {
      EXPECT_EQ(c.at("parents").size(), 0u) << "the root commit has no parent";
    }
    ASSERT_EQ(c.at("changes").size(), 1u);
    EXPECT_EQ(c.at("changes").at(0).at("path").get<std::string>(), "part.obj");
    EXPECT_EQ(c.at("changes").at(0).at("kind").get<std::string>(), "mesh");
    EXPECT_EQ(c.at("changes").at(0).at("status").get<std::string>(), i + 1 < log.size() ? "modified" : "added");
  }
}

TEST_F(HistoryTest, ShowOlderCommit) {
  CliResult r = h.must({"show", "HEAD~2"});
  EXPECT_TRUE(contains(r.out, "commit " + ids[2])) << r.out;
  EXPECT_TRUE(contains(r.out, "    v12")) << r.out;
  EXPECT_TRUE(contains(r.out, "part.obj")) << r.out;
  EXPECT_TRUE(contains(r.out, "faces replaced or added")) << r.out;
  Json j = h.json_of({"show", "--json", "HEAD~2"});
  ASSERT_TRUE(j.is_object());
  EXPECT_EQ(j.at("id").get<std::string>(), ids[2]);
  EXPECT_EQ(j.at("message").get<std::string>(), "v12\n");
  EXPECT_EQ(j.at("parents").at(0).get<std::string>(), ids[3]);
  CliResult bad = h.run({"show", "HEAD~14"});
  EXPECT_EQ(bad.exit, kExitError) << bad.describe();
  EXPECT_FALSE(bad.err.empty());
}

TEST_F(HistoryTest, CheckoutOldVersionOfPathRestoresItExactly) {
  // A sanity check of the comparison itself: neighbouring versions differ.
  EXPECT_NE(h.mesh_equal(version_file(9), version_file(10), true).exit, 0);

  CliResult co = h.run({"checkout", "HEAD~5", "--", "part.obj"});
  ASSERT_EQ(co.exit, 0) << co.describe();
  CliResult eq = h.mesh_equal(version_file(9), h.path("part.obj"), true);
  EXPECT_EQ(eq.exit, 0) << eq.describe();
  // Like git, `checkout REV -- PATH` also stages the old version; HEAD does not move.
  Json s = h.status_json();
  EXPECT_EQ(s.at("head").get<std::string>(), ids[0]);
  EXPECT_EQ(s.at("branch").get<std::string>(), "main");
  ASSERT_EQ(s.at("staged").size(), 1u);
  EXPECT_EQ(s.at("staged").at(0).at("status").get<std::string>(), "modified");
  EXPECT_EQ(s.at("unstaged").size(), 0u);
  // Committing it makes a 15th commit whose tree equals version 9's.
  CliResult c = h.must({"commit", "-q", "-m", "back to v9"});
  EXPECT_EQ(h.json_of({"cat-object", "--json", "HEAD"}).at("tree").get<std::string>(),
            h.json_of({"cat-object", "--json", id_of(9)}).at("tree").get<std::string>());
  // And back to the newest version.
  ASSERT_EQ(h.run({"checkout", "HEAD~1", "--", "part.obj"}).exit, 0);
  EXPECT_EQ(h.mesh_equal(version_file(14), h.path("part.obj"), true).exit, 0);
}

TEST_F(HistoryTest, RevisionsResolve) {
  EXPECT_EQ(resolve("HEAD"), ids[0]);
  EXPECT_EQ(resolve("@"), ids[0]);
  EXPECT_EQ(resolve("main"), ids[0]);
  EXPECT_EQ(resolve("HEAD~2"), ids[2]);
  EXPECT_EQ(resolve("HEAD~"), ids[1]);
  EXPECT_EQ(resolve("main^"), ids[1]);
  EXPECT_EQ(resolve("main^^"), ids[2]);
  EXPECT_EQ(resolve("HEAD^1"), ids[1]);
  EXPECT_EQ(resolve("HEAD^0"), ids[0]);
  EXPECT_EQ(resolve("HEAD~1~1"), ids[2]);
  EXPECT_EQ(resolve("HEAD~13"), ids[13]);
  EXPECT_EQ(resolve("refs/heads/main~3"), ids[3]);
  EXPECT_EQ(resolve(ids[5]), ids[5]);
  EXPECT_EQ(resolve(ids[5].substr(0, 8)), ids[5]) << "short id (8 hex digits)";
  EXPECT_EQ(resolve(ids[5].substr(0, 8) + "~1"), ids[6]);
  EXPECT_EQ(resolve("HEAD~14"), "") << "beyond the root";
  EXPECT_EQ(resolve("nosuchbranch"), "");
  EXPECT_EQ(resolve("HEAD^2"), "") << "a commit with one parent has no second parent";
  CliResult bad = h.run({"log", "-n", "1", "nosuchbranch"});
  EXPECT_EQ(bad.exit, kExitError);
  EXPECT_TRUE(contains(bad.err, "nosuchbranch")) << bad.describe();
  // Short ids work for the other commands too.
  CliResult show = h.run({"show", ids[7].substr(0, 8)});
  EXPECT_EQ(show.exit, 0) << show.describe();
  EXPECT_TRUE(contains(show.out, ids[7]));
}

TEST_F(HistoryTest, FsckAndGcKeepEveryVersion) {
  CliResult f1 = h.run({"fsck"});
  EXPECT_EQ(f1.exit, 0) << f1.describe();
  EXPECT_TRUE(contains(f1.out, "no problems")) << f1.out;
  CliResult gc = h.run({"gc"});
  ASSERT_EQ(gc.exit, 0) << gc.describe();
  CliResult f2 = h.run({"fsck"});
  EXPECT_EQ(f2.exit, 0) << f2.describe();
  EXPECT_EQ(h.commit_ids(), ids) << "gc changed the history";
  std::string why;
  EXPECT_TRUE(h.status_clean(&why)) << why;
  for (int v = 1; v <= kVersions; ++v) {
    expect_version(id_of(v), v);
    if (::testing::Test::HasFatalFailure()) return;
  }
  // A second gc changes nothing that matters.
  ASSERT_EQ(h.run({"gc", "-q"}).exit, 0);
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
  expect_version("HEAD~5", 9);
}

// gc packs the small objects and the reflog (docs/format.md, "Packs"): short ids, log
// --stat, the reflog, new commits on top, a clone and a second gc all work on what it
// packed, and the repository is smaller.
TEST_F(HistoryTest, PackedObjectsServeEveryCommand) {
  const std::string stat_before = h.must({"log", "--stat"}).out;
  const std::string reflog_before = h.must({"reflog"}).out;
  const uintmax_t before = fs::file_size(h.path(".mvcs/data.mdb"));
  ASSERT_EQ(h.run({"gc", "-q"}).exit, 0);
  EXPECT_LT(fs::file_size(h.path(".mvcs/data.mdb")), before * 9 / 10);
  EXPECT_EQ(h.must({"log", "--stat"}).out, stat_before);
  EXPECT_EQ(h.must({"reflog"}).out, reflog_before);
  EXPECT_EQ(h.must({"cat-object", "-t", id_of(3).substr(0, 8)}).out, "commit\n");
  EXPECT_EQ(resolve(id_of(4).substr(0, 6)), id_of(4));
  expect_version(id_of(2).substr(0, 10), 2);
  if (::testing::Test::HasFatalFailure()) return;

  // New loose objects beside the pack; then a second gc packs them too.
  h.copy_in(version_file(1), "part.obj");
  ASSERT_EQ(h.run({"commit", "-q", "-a", "-m", "back to v1"}).exit, 0);
  EXPECT_EQ(h.must({"reflog"}).out.substr(0, 8), h.commit_ids().front().substr(0, 7) + " ");
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
  ASSERT_EQ(h.run({"gc", "-q"}).exit, 0);
  CliResult f = h.run({"fsck"});
  EXPECT_EQ(f.exit, 0) << f.describe();
  EXPECT_TRUE(contains(f.out, "checked " + std::to_string(3 * (kVersions + 1)) + " objects")) << f.out;
  expect_version("HEAD~1", kVersions);
  if (::testing::Test::HasFatalFailure()) return;

  // A clone reads every object out of the pack.
  const fs::path clone = h.root() / "clone";
  CliResult c = h.run({"clone", "-q", h.work().string(), clone.string()});
  ASSERT_EQ(c.exit, 0) << c.describe();
  CliOptions there;
  there.cwd = "../clone";
  EXPECT_EQ(h.run({"fsck", "-q"}, there).exit, 0);
  EXPECT_EQ(h.run({"log", "--format=%H"}, there).out, h.must({"log", "--format=%H"}).out);

  // A damaged block or index is an fsck problem (exit 1), and gc refuses to touch it.
  auto poke = [&](const std::string& key, const std::function<void(std::string&)>& edit) {
    auto repo = vcs::Repository::open(h.work());
    auto txn = repo.begin(true);
    std::string value = *txn->get(vcs::Table::Packs, key);
    edit(value);
    txn->put(vcs::Table::Packs, key, value);
    txn->commit();
  };
  const std::string block0 = std::string("b") + std::string(7, '\0') + '\x02' + std::string(4, '\0');
  std::string saved;
  poke(block0, [&](std::string& v) {
    saved = v;
    v[v.size() / 2] ^= 0x20;
  });
  CliResult damaged = h.run({"fsck"});
  EXPECT_EQ(damaged.exit, 1) << damaged.describe();
  EXPECT_TRUE(contains(damaged.out + damaged.err, "pack block 0")) << damaged.describe();
  CliResult refused = h.run({"gc"});
  EXPECT_EQ(refused.exit, 2) << refused.describe();
  poke(block0, [&](std::string& v) { v = saved; });
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
  poke("i", [&](std::string& v) {
    saved = v;
    v.resize(v.size() - 1);
  });
  damaged = h.run({"fsck"});
  EXPECT_EQ(damaged.exit, 1) << damaged.describe();
  EXPECT_TRUE(contains(damaged.out + damaged.err, "pack index")) << damaged.describe();
  poke("i", [&](std::string& v) { v = saved; });
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

}  // namespace
}  // namespace mvcs::test
