// `mvcs bisect` end to end, beside `git bisect` on the same shape of history: eight
// commits, the fifth breaks things (a NaN vertex in the mesh for mvcs, found by `mvcs
// lint`, the ready check; a BROKEN line for git). By hand (start, bad, good ...), the
// steps git prints with the same counts; by `bisect run`, the first bad commit; reset
// goes back to the branch.
#include <gtest/gtest.h>

#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"
#include "tests/commands/GitSandbox.h"

namespace mvcs::test {
namespace {

constexpr int kCommits = 8, kFirstBad = 5;

class BisectCli : public ::testing::Test {
 protected:
  void SetUp() override {
    h.init();
    for (int i = 1; i <= kCommits; ++i) {
      // Snapshots of a real session; from the fifth on, with one NaN vertex appended.
      std::string mesh = read_whole_file(boxship(20 * i));
      if (i >= kFirstBad) mesh += "v nan 0 0\n";
      h.write("ship.obj", mesh);
      h.must({"add", "ship.obj"});
      h.must({"commit", "-q", "-m", "step " + std::to_string(i)});
      std::string text = "step " + std::to_string(i) + "\n" + (i >= kFirstBad ? "BROKEN\n" : "");
      git.write("a.txt", text);
      git.commit_all("step " + std::to_string(i));
    }
    ids = h.commit_ids();  // newest first
    ASSERT_EQ(ids.size(), size_t(kCommits));
    for (const std::string& line : split_lines(git.must({"log", "--format=%H"}).out)) git_ids.push_back(line);
    ASSERT_EQ(git_ids.size(), size_t(kCommits));
  }
  // The commit of step i (1-based).
  const std::string& mvcs_step(int i) const { return ids[size_t(kCommits - i)]; }
  const std::string& git_step(int i) const { return git_ids[size_t(kCommits - i)]; }

  CliHarness h;
  GitSandbox git{h};
  std::vector<std::string> ids, git_ids;
};

// The lines that do not name commits: "Bisecting: 3 revisions left to test after this
// (roughly 2 steps)", "status: ...", "... is the first bad commit" (ids cut).
std::vector<std::string> shape(const std::string& out) {
  std::vector<std::string> lines;
  for (const std::string& l : split_lines(out)) {
    if (l.rfind("Bisecting: ", 0) == 0 || l.rfind("status: ", 0) == 0) lines.push_back(l);
    if (contains(l, " is the first bad commit")) lines.push_back(l.substr(l.find(' ')));
  }
  return lines;
}

TEST_F(BisectCli, ByHandTheStepsAreGits) {
  CliResult gs = git.must({"bisect", "start"});
  CliResult ms = h.must({"bisect", "start"});
  EXPECT_EQ(shape(ms.out), shape(gs.out)) << ms.out << "\n" << gs.out;
  CliResult gb = git.must({"bisect", "bad"});
  CliResult mb = h.must({"bisect", "bad"});
  EXPECT_EQ(shape(mb.out), shape(gb.out)) << mb.out << "\n" << gb.out;
  CliResult gg = git.must({"bisect", "good", git_step(1)});
  CliResult mg = h.must({"bisect", "good", mvcs_step(1)});
  ASSERT_FALSE(shape(mg.out).empty()) << mg.out;
  EXPECT_EQ(shape(mg.out), shape(gg.out)) << mg.out << "\n" << gg.out;
  // Answer each step as the check would, until both name the fifth commit.
  for (int round = 0; round < 5; ++round) {
    std::string g_head = split_lines(git.must({"rev-parse", "HEAD"}).out).at(0);
    std::string m_head = h.log_json({"-n", "1"}).at(0).at("id").get<std::string>();
    int g_at = 0, m_at = 0;
    for (int i = 1; i <= kCommits; ++i) {
      if (git_step(i) == g_head) g_at = i;
      if (mvcs_step(i) == m_head) m_at = i;
    }
    ASSERT_NE(m_at, 0) << "HEAD is one of the commits";
    EXPECT_EQ(m_at, g_at) << "the same commit to test, round " << round;
    CliResult gr = git.must({"bisect", g_at >= kFirstBad ? "bad" : "good"});
    CliResult mr = h.must({"bisect", m_at >= kFirstBad ? "bad" : "good"});
    EXPECT_EQ(shape(mr.out), shape(gr.out)) << mr.out << "\n" << gr.out;
    if (contains(gr.out, "is the first bad commit")) {
      EXPECT_TRUE(contains(mr.out, mvcs_step(kFirstBad) + " is the first bad commit")) << mr.out;
      EXPECT_TRUE(contains(mr.out, "step 5")) << "the commit is shown\n" << mr.out;
      break;
    }
  }
  git.must({"bisect", "reset"});
  CliResult reset = h.must({"bisect", "reset"});
  EXPECT_TRUE(contains(reset.out, "branch 'main'")) << reset.out;
  EXPECT_EQ(h.log_json({"-n", "1"}).at(0).at("id").get<std::string>(), ids[0]);
  EXPECT_TRUE(contains(h.must({"status"}).out, "On branch main"));
  EXPECT_TRUE(h.status_clean());
}

TEST_F(BisectCli, RunFindsTheCommitThatBrokeTheMesh) {
  // git: the check is a script; mvcs: lint itself (a NaN is an error: exit 1, "bad").
  write_whole_file(git.path("../check.sh"), "#!/bin/sh\n! grep -q BROKEN a.txt\n");
  fs::permissions(git.path("../check.sh"), fs::perms::owner_all);
  git.must({"bisect", "start", git_step(kCommits), git_step(1)});
  CliResult gr = git.run({"bisect", "run", git.path("../check.sh").string()});
  ASSERT_EQ(gr.exit, 0) << gr.describe();
  EXPECT_TRUE(contains(gr.out, git_step(kFirstBad) + " is the first bad commit")) << gr.out;

  h.must({"bisect", "start", "HEAD", mvcs_step(1)});
  CliResult mr = h.run({"bisect", "run", MVCS_BINARY, "lint", "-q", "ship.obj"});
  ASSERT_EQ(mr.exit, kExitOk) << mr.describe();
  EXPECT_TRUE(contains(mr.out, mvcs_step(kFirstBad) + " is the first bad commit")) << mr.out;
  EXPECT_TRUE(contains(mr.out, "bisect found first bad commit")) << mr.out;
  EXPECT_TRUE(contains(gr.out, "bisect found first bad commit")) << gr.out;
  size_t g_runs = 0, m_runs = 0;
  for (const auto& l : split_lines(gr.out)) g_runs += l.rfind("running ", 0) == 0;
  for (const auto& l : split_lines(mr.out)) m_runs += l.rfind("running ", 0) == 0;
  EXPECT_EQ(m_runs, g_runs) << "as many checks as git ran\n" << mr.out << "\n" << gr.out;
  h.must({"bisect", "reset"});
  EXPECT_EQ(h.log_json({"-n", "1"}).at(0).at("id").get<std::string>(), ids[0]);
  EXPECT_TRUE(h.status_clean());
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST_F(BisectCli, RefusalsAndAFailingCheck) {
  EXPECT_EQ(h.run({"bisect", "good"}).exit, kExitError) << "no bisect in progress";
  EXPECT_EQ(h.run({"bisect", "reset"}).exit, kExitError);
  EXPECT_EQ(h.run({"bisect", "sideways"}).exit, kExitError);
  h.must({"bisect", "start"});
  EXPECT_EQ(h.run({"bisect", "start"}).exit, kExitError) << "one at a time";
  h.must({"bisect", "bad", mvcs_step(1)});
  CliResult wrong = h.run({"bisect", "good", mvcs_step(8)});
  EXPECT_EQ(wrong.exit, kExitError) << "good after bad, the wrong way round\n" << wrong.describe();
  h.must({"bisect", "reset"});
  // A check killed by a signal stops the run, and the bisect stays for the user.
  h.must({"bisect", "start", "HEAD", mvcs_step(1)});
  CliResult killed = h.run({"bisect", "run", "/bin/sh", "-c", "kill -9 $$"});
  EXPECT_EQ(killed.exit, kExitError) << killed.describe();
  EXPECT_TRUE(contains(killed.err, "bisect run failed")) << killed.describe();
  h.must({"bisect", "reset"});
  EXPECT_TRUE(h.status_clean());
}

}  // namespace
}  // namespace mvcs::test
