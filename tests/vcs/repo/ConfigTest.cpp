// Config values survive whatever they hold: written as git writes them, read as git
// reads them (checked against git itself), and no value can add a line to the file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "vcs/base/Error.h"
#include "vcs/repo/Config.h"
#include "tests/TestPath.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

const std::vector<std::string> kHostile = {
    "Eve\n[core]\n\tformatversion = 99",  // the red-team value: a section of its own
    "  leading and trailing  ",
    "\ttabbed\t",
    "semi;colon # and hash",
    "quote \" and back\\slash \\n literally",
    "ends with a backslash\\",
    "back\bspace",
    "",
    "\r carriage return \r",
};

class ConfigFile : public ::testing::Test {
 protected:
  void SetUp() override {
    file_ = test::fresh_test_path("config");
  }
  void TearDown() override { fs::remove(file_); }
  std::string text() {
    std::ifstream in(file_);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  // `git config -f FILE --get KEY`, with the trailing newline git adds removed.
  std::string git_get(const std::string& key) {
    std::string cmd = "git config -f '" + file_.string() + "' --get " + key;
    FILE* p = ::popen(cmd.c_str(), "r");
    std::string out;
    char buf[256];
    for (size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
    EXPECT_EQ(::pclose(p), 0) << cmd;
    if (!out.empty() && out.back() == '\n') out.pop_back();
    return out;
  }
  fs::path file_;
};

TEST_F(ConfigFile, HostileValuesRoundTripAndGitReadsThemTheSame) {
  Config c = Config::load(file_);
  for (size_t i = 0; i < kHostile.size(); ++i) c.set("user.v" + std::to_string(i), kHostile[i]);
  c.save();
  std::string t = text();
  EXPECT_EQ(t.find("\n[core]"), std::string::npos) << "a value started a section:\n" << t;
  EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), long(kHostile.size()) + 1) << "a value added a line:\n" << t;
  Config back = Config::load(file_);
  EXPECT_EQ(back.entries().size(), kHostile.size()) << t;
  EXPECT_FALSE(back.get("core.formatversion")) << t;
  for (size_t i = 0; i < kHostile.size(); ++i) {
    EXPECT_EQ(back.get("user.v" + std::to_string(i)), kHostile[i]) << t;
    // git's own reader agrees (it has no key for a "\r" at the ends: it trims them).
    if (kHostile[i].find('\r') == std::string::npos)
      EXPECT_EQ(git_get("user.v" + std::to_string(i)), kHostile[i]) << t;
  }
}

TEST_F(ConfigFile, ReadsWhatGitWrites) {
  for (size_t i = 0; i < kHostile.size(); ++i) {
    if (kHostile[i].find_first_of("\r\b") != std::string::npos) continue;  // git writes these raw
    std::string cmd = "git config -f '" + file_.string() + "' user.v" + std::to_string(i) + " \"$V\"";
    ASSERT_EQ(::setenv("V", kHostile[i].c_str(), 1), 0);
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  }
  ::unsetenv("V");
  Config c = Config::load(file_);
  for (size_t i = 0; i < kHostile.size(); ++i)
    if (kHostile[i].find_first_of("\r\b") == std::string::npos)
      EXPECT_EQ(c.get("user.v" + std::to_string(i)), kHostile[i]) << text();
}

TEST_F(ConfigFile, OlderFilesWithRawValuesStillRead) {
  std::ofstream(file_) << "[core]\n\tformatversion = 1\n[user]\n\tname = Ada Artist\n\tpath = C:\\assets\\ship\n"
                       << "\turl = mvcs://host:9419/team/ship.mvcs\n";
  Config c = Config::load(file_);
  EXPECT_EQ(c.get("core.formatversion"), "1");
  EXPECT_EQ(c.get("user.name"), "Ada Artist");
  EXPECT_EQ(c.get("user.path"), "C:\\assets\\ship");
  EXPECT_EQ(c.get("user.url"), "mvcs://host:9419/team/ship.mvcs");
}

TEST_F(ConfigFile, KeysTheFileCannotHoldAreRefused) {
  Config c = Config::load(file_);
  for (std::string key : {"user.na\nme", "user.na\tme", "user.a=b", "user.[x]", "nodot", "user.a b", "user.\x7f"})
    EXPECT_THROW(c.set(key, "v"), Error) << key;
  c.set("branch.feature/x.remote", "origin");  // branch names go into keys as they are
  c.save();
  EXPECT_EQ(Config::load(file_).get("branch.feature/x.remote"), "origin");
}

}  // namespace
}  // namespace mvcs::vcs
