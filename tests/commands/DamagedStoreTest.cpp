// Red team (issue 14, item 6): a truncated or overwritten data.mdb. Every command used to
// die of SIGBUS (truncation) or an LMDB assertion (a zeroed branch page), fsck included;
// now each reports the damage (fsck: exit 1, "the store is damaged at the LMDB level"),
// and `mvcs salvage DEST` copies out every readable, verified object and ref.
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

class DamagedStore : public ::testing::Test {
 protected:
  // A history of 31 commits over ten meshes and a growing set of text files: enough
  // objects for LMDB to have branch pages.
  void SetUp() override {
    h.init();
    for (int i = 0; i < 10; ++i) {
      char name[64];
      std::snprintf(name, sizeof name, "workflows/boxship/%04d.obj", 10 + 3 * i);
      h.copy_shared(name, "m" + std::to_string(i) + ".obj");
      h.write("b" + std::to_string(i) + ".txt", "blob " + std::to_string(i) + "\n");
    }
    h.must({"add", "."});
    h.must({"commit", "-q", "-m", "base"});
    for (int r = 1; r <= 30; ++r) {
      h.write("n" + std::to_string(r) + ".txt", "note " + std::to_string(r) + "\n");
      h.must({"add", "."});
      h.must({"commit", "-q", "-m", "c" + std::to_string(r)});
    }
    good_ = read_whole_file(store());
    ASSERT_EQ(good_.size() % kPage, 0u);
  }
  fs::path store() const { return h.path(".mvcs/data.mdb"); }
  void damage(const std::string& bytes) {
    std::error_code ec;
    fs::remove(h.path(".mvcs/lock.mdb"), ec);
    write_whole_file(store(), bytes);
  }
  // No command may crash; fsck answers "no" and names the damage, or finds nothing wrong
  // (a page LMDB no longer uses).
  void expect_reported(const std::string& what) {
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{{"status"}, {"log", "--oneline"}}) {
      CliResult r = h.run(args);
      EXPECT_EQ(r.signal, 0) << what << ": " << r.describe();
      EXPECT_TRUE(r.exit == 0 || r.exit == kExitError) << what << ": " << r.describe();
    }
    CliResult f = h.run({"fsck"});
    EXPECT_EQ(f.signal, 0) << what << ": " << f.describe();
    if (f.exit == 0) return;
    ++reported_;
    EXPECT_EQ(f.exit, kExitNo) << what << ": " << f.describe();
    EXPECT_TRUE(contains(f.out, "the store is damaged at the LMDB level") || contains(f.out, "error: "))
        << what << ": " << f.describe();
    if (contains(f.out, "damaged at the LMDB level")) ++lmdb_level_;
  }

  static constexpr size_t kPage = 4096;
  CliHarness h;
  std::string good_;
  int reported_ = 0, lmdb_level_ = 0;
};

TEST_F(DamagedStore, TruncatedStoreIsReportedNotACrash) {
  size_t pages = good_.size() / kPage;
  for (size_t keep : {size_t(2), size_t(3), pages / 2, pages - 1}) {
    for (size_t extra : {size_t(0), size_t(1000)}) {
      damage(good_.substr(0, keep * kPage + extra));
      expect_reported("cut to " + std::to_string(keep * kPage + extra) + " bytes");
      CliResult f = h.run({"fsck"});
      EXPECT_TRUE(contains(f.out, "the store is damaged at the LMDB level")) << f.describe();
      EXPECT_TRUE(contains(f.out, "cut short")) << f.describe();
      CliResult s = h.run({"status"});
      EXPECT_TRUE(contains(s.err, "damaged at the LMDB level")) << s.describe();
    }
  }
  EXPECT_EQ(reported_, 8);
}

TEST_F(DamagedStore, EveryZeroedPageIsReportedNotACrash) {
  size_t pages = good_.size() / kPage;
  for (size_t p = 2; p < pages; ++p) {
    std::string bytes = good_;
    std::fill(bytes.begin() + long(p * kPage), bytes.begin() + long((p + 1) * kPage), '\0');
    damage(bytes);
    expect_reported("page " + std::to_string(p) + " zeroed");
  }
  EXPECT_GT(reported_, 0);
  EXPECT_GT(lmdb_level_, 0) << "no zeroed page reached LMDB's own checks";
}

TEST_F(DamagedStore, SalvageCopiesEveryReadableObjectAndRef) {
  // Find a zeroed page that costs some history but not all of it.
  size_t pages = good_.size() / kPage;
  bool found = false;
  for (size_t p = 2; p < pages && !found; ++p) {
    std::string bytes = good_;
    std::fill(bytes.begin() + long(p * kPage), bytes.begin() + long((p + 1) * kPage), '\0');
    damage(bytes);
    if (h.run({"fsck", "-q"}).exit == 0) continue;
    std::error_code ec;
    fs::remove_all(h.path("../saved.mvcs"), ec);
    CliResult s = h.run({"salvage", h.path("../saved.mvcs").string()});
    EXPECT_EQ(s.signal, 0) << s.describe();
    ASSERT_TRUE(s.exit == 0 || s.exit == kExitNo) << s.describe();
    EXPECT_TRUE(contains(s.out, "objects copied")) << s.describe();
    CliResult f = h.run({"fsck"}, CliOptions{.cwd = "../saved.mvcs"});
    EXPECT_EQ(f.exit, 0) << "page " << p << ": the salvaged store is not sound\n" << f.describe();
    if (s.exit == 0) {
      // Nothing was lost: the salvaged history is the whole history.
      CliResult log = h.run({"log", "--oneline"}, CliOptions{.cwd = "../saved.mvcs"});
      EXPECT_EQ(split_lines(log.out).size(), 31u) << log.describe();
    } else {
      // What was lost is named: objects that did not read back, or refs it could not restore.
      EXPECT_TRUE(contains(s.out, "could not be read: ") || contains(s.out, "ref not restored: ")) << s.describe();
      found = true;
    }
  }
  // An undamaged store salvages whole.
  damage(good_);
  std::error_code ec;
  fs::remove_all(h.path("../whole.mvcs"), ec);
  CliResult s = h.run({"salvage", h.path("../whole.mvcs").string()});
  EXPECT_EQ(s.exit, 0) << s.describe();
  CliResult log = h.run({"log", "--oneline"}, CliOptions{.cwd = "../whole.mvcs"});
  EXPECT_EQ(log.out, h.run({"log", "--oneline"}).out);
  EXPECT_EQ(h.run({"clone", "-q", h.path("../whole.mvcs").string(), "../again"}).exit, 0);
}

}  // namespace
}  // namespace mvcs::test
