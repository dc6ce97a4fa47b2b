// `mvcs help CMD`, the bash completion script and the man pages, all generated from the
// commands' CLI11 definitions: help prints what --help prints; completion, run in a real
// bash as bash runs it, offers commands, options, branch names and paths; the build
// writes the script and one man page per command, which man renders.
#include <gtest/gtest.h>

#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"
#include "tests/commands/GitSandbox.h"

namespace mvcs::test {
namespace {

fs::path build_share() { return fs::path(MVCS_BINARY).parent_path() / "share"; }

TEST(HelpCli, HelpCommandPrintsThatCommandsHelp) {
  CliHarness h;
  CliResult help = h.run({"help", "merge"});
  CliResult own = h.run({"merge", "--help"});
  EXPECT_EQ(help.exit, kExitOk) << help.describe();
  EXPECT_EQ(help.out, own.out);
  EXPECT_TRUE(contains(help.out, "--abort")) << help.out;
  EXPECT_EQ(h.run({"help"}).out, h.run({"--help"}).out) << "without a command: the list";
  // An unknown command fails, as `git help` does.
  GitSandbox git(h);
  CliResult gbad = git.run({"help", "no-such-command"});
  CliResult bad = h.run({"help", "no-such-command"});
  EXPECT_NE(gbad.exit, 0) << gbad.describe();
  EXPECT_EQ(bad.exit, kExitError) << bad.describe();
  EXPECT_TRUE(contains(bad.err, "mvcs: error: 'no-such-command' is not an mvcs command")) << bad.describe();
  // Every command in the list has its help.
  for (const std::string& line : split_lines(h.run({"--help"}).out)) {
    if (line.size() < 3 || line.substr(0, 2) != "  ") continue;
    std::string name = line.substr(2, line.find(' ', 2) - 2);
    CliResult r = h.run({"help", name});
    EXPECT_EQ(r.exit, kExitOk) << name << "\n" << r.describe();
    EXPECT_TRUE(contains(r.out, "mvcs " + name)) << r.out;
  }
}

class Completion : public ::testing::Test {
 protected:
  void SetUp() override {
    script = h.io() / "mvcs-completion.bash";
    CliResult r = h.run({"completion", "bash"});
    ASSERT_EQ(r.exit, kExitOk) << r.describe();
    EXPECT_EQ(r.err, "") << "reading the options runs no command";
    write_whole_file(script, r.out);
  }
  // What bash offers after `words` (the last one is being completed), run as bash's
  // programmable completion runs the function.
  std::vector<std::string> offered(const std::vector<std::string>& words, const std::string& cwd = "") {
    std::string array = "'" + std::string(MVCS_BINARY) + "'";
    for (const auto& w : words) array += " '" + w + "'";
    std::string body = "source '" + script.string() + "'; COMP_WORDS=(" + array + "); COMP_CWORD=" +
                       std::to_string(words.size()) + "; _mvcs; printf '%s\\n' \"${COMPREPLY[@]}\"";
    CliOptions o;
    o.cwd = cwd;
    CliResult r = h.run_program({"/bin/bash", "-c", body}, o);
    EXPECT_EQ(r.exit, 0) << r.describe();
    std::vector<std::string> out;
    for (const auto& l : split_lines(r.out))
      if (!l.empty()) out.push_back(l);
    return out;
  }
  static bool has(const std::vector<std::string>& v, const std::string& x) {
    return std::find(v.begin(), v.end(), x) != v.end();
  }

  CliHarness h;
  fs::path script;
};

TEST_F(Completion, CommandsOptionsBranchesAndPaths) {
  auto me = offered({"me"});
  EXPECT_TRUE(has(me, "merge")) << "merge after `mvcs me`";
  EXPECT_TRUE(has(me, "merge-file"));
  EXPECT_FALSE(has(me, "log"));
  auto opts = offered({"merge", "--ab"});
  EXPECT_EQ(opts, std::vector<std::string>{"--abort"});
  EXPECT_TRUE(has(offered({"cherry-pick", "--"}), "--continue"));

  h.init();
  h.copy_in(boxship(10), "ship.obj");
  h.must({"add", "ship.obj"});
  h.must({"commit", "-q", "-m", "one"});
  h.must({"branch", "wings-v2"});
  h.must({"branch", "engines"});
  h.must({"tag", "v1.0"});
  auto branches = offered({"switch", ""});
  EXPECT_TRUE(has(branches, "wings-v2") && has(branches, "engines") && has(branches, "main"))
      << "a branch name after `mvcs switch `";
  EXPECT_FALSE(has(branches, "ship.obj")) << "switch takes branches, not paths";
  EXPECT_FALSE(has(branches, "v1.0")) << "nor tags";
  EXPECT_EQ(offered({"switch", "wi"}), std::vector<std::string>{"wings-v2"});
  EXPECT_TRUE(has(offered({"merge", ""}), "v1.0")) << "merge takes any revision";
  EXPECT_TRUE(has(offered({"add", "sh"}), "ship.obj")) << "add takes paths";
  EXPECT_TRUE(has(offered({"log", "--", "sh"}), "ship.obj")) << "paths after --";
  EXPECT_TRUE(has(offered({"help", "cl"}), "clone")) << "help takes commands";
}

TEST_F(Completion, TheBuildWritesTheScriptAndAManPagePerCommand) {
  // Generated right after the binary links, so it is this binary's.
  fs::path installed = build_share() / "bash-completion/completions/mvcs";
  ASSERT_TRUE(fs::exists(installed)) << installed;
  EXPECT_EQ(read_whole_file(installed), read_whole_file(script));

  fs::path man1 = build_share() / "man/man1";
  size_t commands = 0;
  for (const std::string& line : split_lines(h.run({"--help"}).out)) {
    if (line.size() < 3 || line.substr(0, 2) != "  ") continue;
    ++commands;
    std::string name = line.substr(2, line.find(' ', 2) - 2);
    EXPECT_TRUE(fs::exists(man1 / ("mvcs-" + name + ".1"))) << name;
  }
  size_t pages = 0;
  for (const auto& e : fs::directory_iterator(man1)) pages += e.path().extension() == ".1";
  EXPECT_EQ(pages, commands + 1) << "one per command, and mvcs.1";
  // `man mvcs-merge` with the build's pages on MANPATH.
  CliOptions o;
  o.env = {{"MANPATH", (build_share() / "man").string()}, {"MANPAGER", "cat"}, {"MANWIDTH", "100"}, {"LANG", "C"}};
  CliResult man = h.run_program({"/usr/bin/man", "mvcs-merge"}, o);
  ASSERT_EQ(man.exit, 0) << man.describe();
  EXPECT_TRUE(contains(man.out, "mvcs-merge - Join another branch")) << man.out;
  for (const char* option : {"--abort", "--continue", "--strategy-option", "EXIT STATUS"})
    EXPECT_TRUE(contains(man.out, option)) << option << "\n" << man.out;
}

}  // namespace
}  // namespace mvcs::test
