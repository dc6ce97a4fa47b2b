// End-to-end basics of the CLI: help, unknown commands, the exit-code contract, -q, the
// --json shapes (docs/json.md), the repository format version, config and identity.
#include <gtest/gtest.h>

#include <regex>
#include <set>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

bool is_hex_id(const std::string& s) { return std::regex_match(s, std::regex("[0-9a-f]{64}")); }

std::set<std::string> key_set(const Json& o) {
  auto k = keys_of(o);
  return {k.begin(), k.end()};
}

// The command names `mvcs --help` lists under "Commands:".
std::vector<std::string> listed_commands(const std::string& help) {
  std::vector<std::string> out;
  bool in = false;
  for (const auto& line : split_lines(help)) {
    if (line == "Commands:") {
      in = true;
      continue;
    }
    if (!in) continue;
    if (line.empty()) break;
    std::istringstream s(line);
    std::string name;
    s >> name;
    out.push_back(name);
  }
  return out;
}

TEST(CliBasicsTest, HelpWorksForEveryListedCommand) {
  CliHarness h;
  CliResult top = h.run({"--help"});
  ASSERT_EQ(top.exit, 0) << top.describe();
  EXPECT_TRUE(contains(top.out, "usage: mvcs")) << top.out;
  auto commands = listed_commands(top.out);
  ASSERT_GE(commands.size(), 16u) << top.out;
  for (const char* expected : {"init", "add", "rm", "status", "commit", "log", "show", "restore", "checkout",
                               "switch", "branch", "tag", "fsck", "gc", "cat-object", "config"})
    EXPECT_NE(std::find(commands.begin(), commands.end(), expected), commands.end()) << expected;
  for (const auto& cmd : commands) {
    SCOPED_TRACE(cmd);
    for (const char* flag : {"--help", "-h"}) {
      CliResult r = h.run({cmd, flag});  // outside any repository: help needs none
      EXPECT_EQ(r.exit, 0) << r.describe();
      EXPECT_TRUE(contains(r.out, "Usage:") || contains(r.out, "usage:")) << r.describe();
      EXPECT_TRUE(contains(r.out, cmd)) << "the usage should name the command\n" << r.describe();
      EXPECT_TRUE(r.err.empty()) << r.describe();
    }
  }
  EXPECT_EQ(h.run({"help"}).exit, 0);
  EXPECT_EQ(h.run({"-h"}).exit, 0);
  CliResult v = h.run({"--version"});
  EXPECT_EQ(v.exit, 0);
  EXPECT_TRUE(contains(v.out, "mvcs")) << v.describe();
}

TEST(CliBasicsTest, UnknownCommandAndBadUsageExit2) {
  CliHarness h;
  h.init();
  CliResult r = h.run({"frobnicate"});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "frobnicate")) << r.describe();
  EXPECT_TRUE(r.out.empty());
  CliResult none = h.run({});
  EXPECT_EQ(none.exit, kExitError) << none.describe();
  EXPECT_TRUE(contains(none.err, "usage")) << "no command: usage on stderr\n" << none.describe();
  CliResult opt = h.run({"status", "--frobnicate"});
  EXPECT_EQ(opt.exit, kExitError) << opt.describe();
  EXPECT_TRUE(contains(opt.err, "--frobnicate")) << opt.describe();
  CliResult count = h.run({"log", "-n", "notanumber"});
  EXPECT_EQ(count.exit, kExitError) << count.describe();
  EXPECT_EQ(h.run({"add"}).exit, kExitError) << "add needs a path";
  EXPECT_EQ(h.run({"rm"}).exit, kExitError) << "rm needs a path";
  EXPECT_EQ(h.run({"restore"}).exit, kExitError) << "restore needs a path";
  EXPECT_EQ(h.run({"checkout"}).exit, kExitError);
  EXPECT_EQ(h.run({"cat-object"}).exit, kExitError);
}

// git: `commit -m MSG PATH` commits PATH; an argument after the message is never part
// of the message. mvcs may support paths or refuse them, but must not swallow them.
TEST(CliBasicsTest, CommitDoesNotSwallowArgumentsIntoTheMessage) {
  CliHarness h;
  h.init();
  h.write("a.txt", "a\n");
  h.write("b.txt", "b\n");
  ASSERT_EQ(h.run({"add", "."}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "init"}).exit, 0);
  h.write("a.txt", "aa\n");
  h.write("b.txt", "bb\n");
  CliResult r = h.run({"commit", "-m", "msg", "a.txt"});
  EXPECT_TRUE(r.exit == 0 || r.exit == kExitError) << "a path after -m MSG must be committed or refused\n"
                                                   << r.describe();
  if (r.exit == 0) {
    Json top = h.log_json({"-n", "1"}).at(0);
    EXPECT_EQ(top.at("message").get<std::string>(), "msg\n");
    ASSERT_EQ(top.at("changes").size(), 1u);
    EXPECT_EQ(top.at("changes").at(0).at("path").get<std::string>(), "a.txt");
  }
  CliResult e = h.run({"commit", "--allow-empty", "-q", "-m", "empty", "stray"});
  if (e.exit == 0) {
    EXPECT_EQ(h.log_json({"-n", "1"}).at(0).at("message").get<std::string>(), "empty\n")
        << "a stray argument became part of the message";
  } else {
    EXPECT_EQ(e.exit, kExitError) << e.describe();
  }
}

// With unstaged changes and nothing staged, git says "no changes added to commit"; it
// never claims the working tree is clean when it is not.
TEST(CliBasicsTest, NothingToCommitDoesNotClaimADirtyTreeIsClean) {
  CliHarness h;
  h.init();
  h.write("a.txt", "a\n");
  ASSERT_EQ(h.run({"add", "a.txt"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "init"}).exit, 0);
  CliResult clean = h.run({"commit", "-m", "again"});
  EXPECT_EQ(clean.exit, kExitNo);
  EXPECT_TRUE(contains(clean.out, "working tree clean")) << clean.describe();
  h.write("a.txt", "changed\n");
  CliResult dirty = h.run({"commit", "-m", "again"});
  EXPECT_EQ(dirty.exit, kExitNo) << dirty.describe();
  EXPECT_FALSE(contains(dirty.out + dirty.err, "working tree clean"))
      << "the tree has an unstaged change\n" << dirty.describe();
  h.write("new.txt", "untracked\n");
  h.write("a.txt", "a\n");
  CliResult untracked = h.run({"commit", "-m", "again"});
  EXPECT_EQ(untracked.exit, kExitNo);
  EXPECT_FALSE(contains(untracked.out + untracked.err, "working tree clean")) << untracked.describe();
}

TEST(CliBasicsTest, ExitCodeContract) {
  CliHarness h;
  // Outside a repository: an error with a message.
  CliResult outside = h.run({"status"});
  EXPECT_EQ(outside.exit, kExitError) << outside.describe();
  EXPECT_TRUE(contains(outside.err, "not an mvcs repository")) << outside.describe();
  h.init();
  CliResult again = h.run({"init"});
  EXPECT_EQ(again.exit, kExitError) << "init over a repository\n" << again.describe();
  // Nothing to commit is "no".
  CliResult empty = h.run({"commit", "-m", "nothing"});
  EXPECT_EQ(empty.exit, kExitNo) << empty.describe();
  h.copy_shared("meshes/igl_cube.off", "cube.off");
  // A dirty status is still a successful status.
  EXPECT_EQ(h.run({"status"}).exit, 0);
  EXPECT_EQ(h.run({"add", "cube.off"}).exit, 0);
  EXPECT_EQ(h.run({"commit", "-m", "cube"}).exit, 0);
  EXPECT_EQ(h.run({"commit", "-m", "cube"}).exit, kExitNo);
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
  // Errors: bad revision, missing path.
  CliResult badrev = h.run({"show", "nosuchrev"});
  EXPECT_EQ(badrev.exit, kExitError);
  EXPECT_TRUE(contains(badrev.err, "nosuchrev")) << badrev.describe();
  CliResult nopath = h.run({"add", "nosuchfile.obj"});
  EXPECT_EQ(nopath.exit, kExitError);
  EXPECT_TRUE(contains(nopath.err, "nosuchfile.obj")) << nopath.describe();
  // Config: a missing key is "no".
  EXPECT_EQ(h.run({"config", "user.nosuchkey"}).exit, kExitNo);
  // init DIR makes a repository there.
  CliResult sub = h.run({"init", "nested/repo"});
  EXPECT_EQ(sub.exit, 0) << sub.describe();
  EXPECT_TRUE(fs::is_directory(h.path("nested/repo/.mvcs")));
}

TEST(CliBasicsTest, QuietSilencesAddCommitStatus) {
  CliHarness h;
  CliResult init = h.run({"init", "-q"});
  EXPECT_EQ(init.exit, 0);
  EXPECT_EQ(init.out + init.err, "");
  h.copy_shared("meshes/c3d_suzanne.obj", "a.obj");
  h.write("notes.txt", "x\n");

  CliResult add = h.run({"add", "-q", "-v", "a.obj", "notes.txt"});
  EXPECT_EQ(add.exit, 0) << add.describe();
  EXPECT_EQ(add.out + add.err, "") << add.describe();
  CliResult status = h.run({"status", "-q"});
  EXPECT_EQ(status.exit, 0);
  EXPECT_EQ(status.out + status.err, "") << status.describe();
  CliResult commit = h.run({"commit", "-q", "-m", "first"});
  EXPECT_EQ(commit.exit, 0) << commit.describe();
  EXPECT_EQ(commit.out + commit.err, "") << commit.describe();
  CliResult nothing = h.run({"commit", "-q", "-m", "again"});
  EXPECT_EQ(nothing.exit, kExitNo);
  EXPECT_EQ(nothing.out + nothing.err, "") << nothing.describe();
  EXPECT_EQ(h.commit_ids().size(), 1u) << "-q must not change what is done";
  for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
           {"branch", "-q", "b"}, {"tag", "-q", "t"}, {"fsck", "-q"}, {"log", "-q"}, {"switch", "-q", "b"},
           {"checkout", "-q", "main"}, {"gc", "-q"}}) {
    CliResult r = h.run(args);
    EXPECT_EQ(r.exit, 0) << r.describe();
    EXPECT_EQ(r.out + r.err, "") << r.describe();
  }
  // Errors are still printed.
  CliResult err = h.run({"add", "-q", "missing.obj"});
  EXPECT_EQ(err.exit, kExitError);
  EXPECT_FALSE(err.err.empty());

  // Without -q the same commands talk.
  h.write("notes.txt", "y\n");
  CliResult loud = h.run({"add", "-v", "notes.txt"});
  EXPECT_TRUE(contains(loud.out, "notes.txt")) << loud.describe();
  CliResult st = h.run({"status"});
  EXPECT_TRUE(contains(st.out, "On branch main")) << st.describe();
  CliResult c = h.run({"commit", "-m", "second"});
  EXPECT_TRUE(contains(c.out, "[main ")) << c.describe();
  EXPECT_TRUE(contains(c.out, "second")) << c.describe();
}

void expect_change_shape(const Json& c) {
  ASSERT_TRUE(c.is_object());
  EXPECT_TRUE(c.at("path").is_string());
  const std::string status = c.at("status").get<std::string>();
  EXPECT_TRUE(status == "added" || status == "deleted" || status == "modified") << status;
  const std::string kind = c.at("kind").get<std::string>();
  EXPECT_TRUE(kind == "mesh" || kind == "blob") << kind;
  if (kind == "mesh") {
    EXPECT_EQ(key_set(c), (std::set<std::string>{"path", "status", "kind", "faces_added", "faces_removed"}));
    EXPECT_TRUE(c.at("faces_added").is_number());
    EXPECT_TRUE(c.at("faces_removed").is_number());
  } else {
    EXPECT_EQ(key_set(c), (std::set<std::string>{"path", "status", "kind"}));
  }
}

TEST(CliBasicsTest, StatusJsonShape) {
  CliHarness h;
  h.init();
  Json unborn = h.status_json();
  ASSERT_TRUE(unborn.is_object());
  EXPECT_EQ(key_set(unborn), (std::set<std::string>{"branch", "head", "merge", "staged", "unstaged", "untracked"}));
  EXPECT_EQ(unborn.at("branch").get<std::string>(), "main");
  EXPECT_TRUE(unborn.at("head").is_null()) << "no commit yet";
  EXPECT_TRUE(unborn.at("staged").is_array());
  EXPECT_TRUE(unborn.at("unstaged").is_array());
  EXPECT_TRUE(unborn.at("untracked").is_array());

  h.copy_shared("meshes/igl_cube.off", "cube.off");
  h.copy_shared("meshes/igl_2triangles.off", "gone.off");
  h.write("notes.txt", "a\n");
  ASSERT_EQ(h.run({"add", "."}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "one"}).exit, 0);
  // One of each: a staged mesh modification, a staged new blob, an unstaged mesh
  // deletion, an unstaged blob modification, an untracked file.
  h.copy_shared("meshes/igl_halftunnel.off", "cube.off");
  ASSERT_EQ(h.run({"add", "cube.off"}).exit, 0);
  h.write("new.txt", "new\n");
  ASSERT_EQ(h.run({"add", "new.txt"}).exit, 0);
  h.remove("gone.off");
  h.write("notes.txt", "b\n");
  h.write("untracked.bin", "u");
  CliResult raw = h.run({"status", "--json"});
  EXPECT_EQ(split_lines(raw.out).size(), 1u) << "one JSON value on one line";
  Json s = Json::parse(raw.out);
  EXPECT_EQ(s.at("branch").get<std::string>(), "main");
  EXPECT_TRUE(is_hex_id(s.at("head").get<std::string>()));
  EXPECT_EQ(s.at("head").get<std::string>(), h.commit_ids().front());
  ASSERT_EQ(s.at("staged").size(), 2u) << raw.out;
  ASSERT_EQ(s.at("unstaged").size(), 2u) << raw.out;
  for (const auto& c : s.at("staged")) expect_change_shape(c);
  for (const auto& c : s.at("unstaged")) expect_change_shape(c);
  EXPECT_EQ(s.at("staged").at(0).at("path").get<std::string>(), "cube.off");
  EXPECT_EQ(s.at("staged").at(0).at("status").get<std::string>(), "modified");
  EXPECT_EQ(s.at("staged").at(0).at("kind").get<std::string>(), "mesh");
  EXPECT_EQ(s.at("staged").at(1).at("path").get<std::string>(), "new.txt");
  EXPECT_EQ(s.at("staged").at(1).at("status").get<std::string>(), "added");
  EXPECT_EQ(s.at("staged").at(1).at("kind").get<std::string>(), "blob");
  EXPECT_EQ(s.at("unstaged").at(0).at("path").get<std::string>(), "gone.off");
  EXPECT_EQ(s.at("unstaged").at(0).at("status").get<std::string>(), "deleted");
  EXPECT_EQ(s.at("unstaged").at(0).at("faces_removed").dump(), "2");
  EXPECT_EQ(s.at("unstaged").at(0).at("faces_added").dump(), "0");
  EXPECT_EQ(s.at("unstaged").at(1).at("path").get<std::string>(), "notes.txt");
  EXPECT_EQ(s.at("unstaged").at(1).at("status").get<std::string>(), "modified");
  ASSERT_EQ(s.at("untracked").size(), 1u);
  EXPECT_EQ(s.at("untracked").at(0).get<std::string>(), "untracked.bin");

  // Detached: branch is null.
  ASSERT_EQ(h.run({"commit", "-q", "-a", "-m", "two"}).exit, 0);
  ASSERT_EQ(h.run({"checkout", "-q", "HEAD~1"}).exit, 0);
  Json d = h.status_json();
  EXPECT_TRUE(d.at("branch").is_null());
  EXPECT_TRUE(is_hex_id(d.at("head").get<std::string>()));
}

void expect_signature_shape(const Json& s) {
  ASSERT_TRUE(s.is_object());
  EXPECT_EQ(key_set(s), (std::set<std::string>{"name", "email", "time", "tz"}));
  EXPECT_TRUE(s.at("name").is_string());
  EXPECT_TRUE(s.at("email").is_string());
  EXPECT_TRUE(s.at("time").is_number());
  EXPECT_TRUE(s.at("tz").is_number());
}

void expect_commit_shape(const Json& c) {
  ASSERT_TRUE(c.is_object());
  for (const char* k : {"id", "tree", "parents", "author", "committer", "message", "operations", "changes"})
    EXPECT_TRUE(c.contains(k)) << "commit has no '" << k << "'";
  EXPECT_TRUE(is_hex_id(c.at("id").get<std::string>()));
  EXPECT_TRUE(is_hex_id(c.at("tree").get<std::string>()));
  ASSERT_TRUE(c.at("parents").is_array());
  for (const auto& p : c.at("parents")) EXPECT_TRUE(is_hex_id(p.get<std::string>()));
  expect_signature_shape(c.at("author"));
  expect_signature_shape(c.at("committer"));
  EXPECT_TRUE(c.at("message").is_string());
  EXPECT_TRUE(c.at("operations").is_array());
  ASSERT_TRUE(c.at("changes").is_array());
  for (const auto& ch : c.at("changes")) expect_change_shape(ch);
}

// File names are bytes: a Latin-1 name still gives valid JSON (UTF-8, the bad byte as
// U+FFFD), and path_hex / untracked_hex carry the name's raw bytes (docs/json.md).
TEST(CliBasicsTest, JsonStaysValidForNamesThatAreNotUtf8) {
  CliHarness h;
  h.init();
  const std::string naive = "na\xef" "ve.off", cafe = "caf\xe9.off";  // Latin-1 bytes
  h.copy_shared("meshes/igl_cube.off", naive);
  h.copy_shared("meshes/igl_cube.off", cafe);
  h.copy_shared("meshes/igl_cube.off", "plain.off");
  h.must({"add", naive, "plain.off"});
  CliResult raw = h.run({"status", "--json"});
  ASSERT_EQ(raw.exit, 0) << raw.describe();
  Json s = Json::parse(raw.out);  // throws on invalid UTF-8
  ASSERT_EQ(s.at("staged").size(), 2u);
  const Json& bad = s.at("staged").at(0);
  EXPECT_EQ(bad.at("path"), "na\xef\xbf\xbdve.off");
  EXPECT_EQ(bad.at("path_hex"), "6e61ef76652e6f6666");
  EXPECT_EQ(bad.at("status"), "added");
  EXPECT_FALSE(s.at("staged").at(1).contains("path_hex"));  // plain.off is UTF-8
  EXPECT_EQ(s.at("untracked"), Json::parse(R"(["caf\ufffd.off"])"));
  EXPECT_EQ(s.at("untracked_hex"), Json::parse(R"(["636166e92e6f6666"])"));
  // Without such a name there is no untracked_hex.
  h.must({"add", cafe});
  EXPECT_FALSE(h.status_json().contains("untracked_hex"));
  // The same in the other forms that name paths.
  h.must({"commit", "-q", "-m", "latin-1"});
  Json log = h.log_json({"-n", "1"});
  const Json& change = log.at(0).at("changes").at(0);
  EXPECT_EQ(change.at("path_hex"), "636166e92e6f6666");
  h.write(naive, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  Json diff = Json::parse(h.run({"diff", "--json"}).out);
  EXPECT_EQ(diff.at("files").at(0).at("path_hex"), "6e61ef76652e6f6666");
  Json lint = Json::parse(h.run({"lint", "--json", naive}).out);
  EXPECT_EQ(lint.at("files").at(0).at("path_hex"), "6e61ef76652e6f6666");
}

TEST(CliBasicsTest, LogAndShowJsonShape) {
  CliHarness h;
  h.init();
  EXPECT_EQ(h.run({"log", "--json"}).exit, kExitError) << "no commits yet: like git, an error";
  h.copy_shared("meshes/igl_cube.off", "cube.off");
  ASSERT_EQ(h.run({"add", "cube.off"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "one", "-m", "second paragraph"}).exit, 0);
  h.write("notes.txt", "quote \" backslash \\ tab \t newline\n");
  ASSERT_EQ(h.run({"add", "notes.txt"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "two: \"quoted\" \\ \t\x01"}).exit, 0);
  CliResult raw = h.run({"log", "--json"});
  ASSERT_EQ(raw.exit, 0);
  EXPECT_EQ(split_lines(raw.out).size(), 1u) << "one JSON value on one line";
  Json log = Json::parse(raw.out);
  ASSERT_TRUE(log.is_array());
  ASSERT_EQ(log.size(), 2u);
  for (const auto& c : log) expect_commit_shape(c);
  const Json& top = log.at(0);
  const Json& root = log.at(1);
  EXPECT_EQ(top.at("message").get<std::string>(), "two: \"quoted\" \\ \t\x01\n") << "the message survives JSON escaping";
  EXPECT_EQ(root.at("message").get<std::string>(), "one\n\nsecond paragraph\n");
  EXPECT_EQ(root.at("parents").size(), 0u);
  ASSERT_EQ(top.at("parents").size(), 1u);
  EXPECT_EQ(top.at("parents").at(0).get<std::string>(), root.at("id").get<std::string>());
  EXPECT_EQ(top.at("author").at("name").get<std::string>(), kAuthorName);
  EXPECT_EQ(top.at("author").at("email").get<std::string>(), kAuthorEmail);
  EXPECT_EQ(top.at("author").at("time").dump(), "1700000000");
  EXPECT_EQ(top.at("author").at("tz").dump(), "0");
  ASSERT_EQ(top.at("changes").size(), 1u);
  EXPECT_EQ(top.at("changes").at(0).at("path").get<std::string>(), "notes.txt");
  EXPECT_EQ(top.at("changes").at(0).at("kind").get<std::string>(), "blob");
  ASSERT_EQ(root.at("changes").size(), 1u);
  EXPECT_EQ(root.at("changes").at(0).at("faces_added").dump(), "6");

  Json show = h.json_of({"show", "--json"});
  expect_commit_shape(show);
  EXPECT_EQ(show.at("id").get<std::string>(), top.at("id").get<std::string>());
  Json obj = h.json_of({"cat-object", "--json", top.at("id").get<std::string>()});
  EXPECT_EQ(obj.at("type").get<std::string>(), "commit");
  EXPECT_EQ(obj.at("tree").get<std::string>(), top.at("tree").get<std::string>());
  Json tree = h.json_of({"cat-object", "--json", top.at("tree").get<std::string>()});
  EXPECT_EQ(tree.at("type").get<std::string>(), "tree");
  ASSERT_EQ(tree.at("entries").size(), 2u);
  EXPECT_EQ(tree.at("entries").at(0).at("name").get<std::string>(), "cube.off");
  EXPECT_EQ(tree.at("entries").at(0).at("kind").get<std::string>(), "mesh");
  EXPECT_TRUE(is_hex_id(tree.at("entries").at(0).at("content").get<std::string>()));
  EXPECT_EQ(tree.at("entries").at(1).at("kind").get<std::string>(), "blob");
  // The ids are reproducible: the same commits in another repository get the same ids.
  CliHarness h2;
  h2.init();
  h2.copy_shared("meshes/igl_cube.off", "cube.off");
  ASSERT_EQ(h2.run({"add", "cube.off"}).exit, 0);
  ASSERT_EQ(h2.run({"commit", "-q", "-m", "one", "-m", "second paragraph"}).exit, 0);
  EXPECT_EQ(h2.commit_ids().front(), root.at("id").get<std::string>());
}

// A repository of format 1 (before file layouts) is read as it is; the first command that
// writes records the current format (3), and files committed since come back byte for byte.
TEST(CliBasicsTest, FormatOneRepositoriesKeepWorking) {
  CliHarness h;
  h.init();
  h.copy_shared("meshes/c3d_suzanne.obj", "a.obj");
  ASSERT_EQ(h.run({"add", "a.obj"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "a"}).exit, 0);
  std::string config = h.read(".mvcs/config");
  config.replace(config.find("formatversion = 3"), 17, "formatversion = 1");
  h.write(".mvcs/config", config);
  EXPECT_EQ(h.run({"log", "--oneline"}).exit, 0);
  EXPECT_TRUE(contains(h.read(".mvcs/config"), "formatversion = 1")) << "reading rewrote the config";
  h.copy_shared("exports/spot_blender.obj", "b.obj");
  ASSERT_EQ(h.run({"add", "b.obj"}).exit, 0);
  EXPECT_TRUE(contains(h.read(".mvcs/config"), "formatversion = 3")) << h.read(".mvcs/config");
  ASSERT_EQ(h.run({"commit", "-q", "-m", "b"}).exit, 0);
  fs::remove(h.path("b.obj"));
  ASSERT_EQ(h.run({"restore", "b.obj"}).exit, 0);
  EXPECT_EQ(h.read("b.obj"), read_whole_file(shared_data("exports/spot_blender.obj")));
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
}

TEST(CliBasicsTest, NewerFormatVersionIsRefused) {
  CliHarness h;
  h.init();
  h.write("a.txt", "a\n");
  ASSERT_EQ(h.run({"add", "a.txt"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "a"}).exit, 0);
  std::string config = h.read(".mvcs/config");
  ASSERT_TRUE(contains(config, "formatversion = 3")) << config;
  config.replace(config.find("formatversion = 3"), 17, "formatversion = 99");
  h.write(".mvcs/config", config);
  const std::string store_before = read_whole_file(h.path(".mvcs/data.mdb"));
  h.write("b.txt", "b\n");
  for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
           {"status"}, {"log"}, {"add", "b.txt"}, {"commit", "--allow-empty", "-m", "x"}, {"branch", "x"},
           {"tag", "x"}, {"fsck"}, {"gc"}, {"checkout", "HEAD", "--", "a.txt"}, {"cat-object", "HEAD"},
           {"config", "user.name", "Z"}}) {
    CliResult r = h.run(args);
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, "99")) << "the message must give the version\n" << r.describe();
    EXPECT_TRUE(contains(r.err, "version")) << r.describe();
  }
  EXPECT_EQ(h.read(".mvcs/config"), config) << "the config of a newer repository was rewritten";
  EXPECT_TRUE(read_whole_file(h.path(".mvcs/data.mdb")) == store_before) << "the store was written";
  // A garbage version is refused clearly too.
  std::string garbage = config;
  garbage.replace(garbage.find("formatversion = 99"), 18, "formatversion = x1");
  h.write(".mvcs/config", garbage);
  CliResult g = h.run({"status"});
  EXPECT_EQ(g.exit, kExitError) << g.describe();
  EXPECT_TRUE(contains(g.err, "formatversion")) << g.describe();
  // Back to 1, everything works again.
  config.replace(config.find("formatversion = 99"), 18, "formatversion = 1");
  h.write(".mvcs/config", config);
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
  EXPECT_EQ(h.commit_ids().size(), 1u);
}

// Red team (issue 14, item 9): a value with newlines once wrote a section of its own
// and bricked the repository; now it is escaped as git escapes it and reads back whole.
TEST(CliBasicsTest, ConfigValuesWithNewlinesRoundTripAndTheRepositoryStillOpens) {
  CliHarness h;
  h.init();
  const std::string hostile = "Eve\n[core]\n\tformatversion = 99";
  CliResult set = h.run({"config", "user.name", hostile});
  ASSERT_EQ(set.exit, 0) << set.describe();
  CliResult get = h.run({"config", "user.name"});
  EXPECT_EQ(get.exit, 0) << get.describe();
  EXPECT_EQ(get.out, hostile + "\n");
  EXPECT_EQ(h.run({"config", "core.formatversion"}).out, "3\n") << h.read(".mvcs/config");
  EXPECT_EQ(h.run({"status"}).exit, 0) << h.read(".mvcs/config");
  EXPECT_EQ(h.run({"config", "user.email", "  spaced  "}).exit, 0);
  EXPECT_EQ(h.run({"config", "user.email"}).out, "  spaced  \n");
  EXPECT_EQ(h.run({"config", "--unset", "user.name"}).exit, 0);
  CliResult key = h.run({"config", "user.na\nme", "x"});
  EXPECT_EQ(key.exit, kExitError) << key.describe();
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST(CliBasicsTest, ConfigSetGetUnsetList) {
  CliHarness h;
  h.init();
  EXPECT_EQ(h.run({"config", "user.name", "X"}).exit, 0);
  CliResult get = h.run({"config", "user.name"});
  EXPECT_EQ(get.exit, 0) << get.describe();
  EXPECT_EQ(get.out, "X\n");
  EXPECT_EQ(h.run({"config", "user.name", "Name With Spaces"}).exit, 0);
  EXPECT_EQ(h.run({"config", "user.name"}).out, "Name With Spaces\n");
  EXPECT_EQ(h.run({"config", "user.email", "x@example.com"}).exit, 0);
  EXPECT_TRUE(contains(h.read(".mvcs/config"), "Name With Spaces"));

  CliResult list = h.run({"config", "-l"});
  EXPECT_EQ(list.signal, 0) << "config -l crashed\n" << list.describe();
  EXPECT_EQ(list.exit, 0) << list.describe();
  EXPECT_TRUE(contains(list.out, "user.name=Name With Spaces")) << list.describe();
  EXPECT_TRUE(contains(list.out, "user.email=x@example.com")) << list.describe();

  EXPECT_EQ(h.run({"config", "--unset", "user.name"}).exit, 0);
  EXPECT_EQ(h.run({"config", "user.name"}).exit, kExitNo);
  EXPECT_EQ(h.run({"config", "--unset", "user.name"}).exit, kExitNo) << "unsetting a missing key is 'no'";
  CliResult bad = h.run({"config", "nodot", "v"});
  EXPECT_EQ(bad.exit, kExitError) << bad.describe();
  CliResult managed = h.run({"config", "core.formatversion", "1"});
  EXPECT_EQ(managed.exit, kExitError) << managed.describe();
  EXPECT_TRUE(contains(h.read(".mvcs/config"), "formatversion = 3"));
  EXPECT_EQ(h.run({"config", "core.formatversion"}).out, "3\n");

  // --global goes to $HOME/.mvcsconfig (HOME is the sandbox's), or $MVCS_CONFIG_GLOBAL.
  EXPECT_EQ(h.run({"config", "--global", "user.name", "Global"}).exit, 0);
  EXPECT_TRUE(contains(read_whole_file(h.home() / ".mvcsconfig"), "Global"));
  EXPECT_EQ(h.run({"config", "user.name"}).out, "Global\n") << "the repository falls back to the global value";
  EXPECT_EQ(h.run({"config", "user.name", "Local"}).exit, 0);
  EXPECT_EQ(h.run({"config", "user.name"}).out, "Local\n") << "the repository's value wins";
  EXPECT_EQ(h.run({"config", "--global", "user.name"}).out, "Global\n");
  CliResult list2 = h.run({"config", "--list"});
  EXPECT_EQ(list2.exit, 0) << list2.describe();
  EXPECT_TRUE(contains(list2.out, "user.name=Global")) << list2.describe();
  EXPECT_TRUE(contains(list2.out, "user.name=Local")) << list2.describe();
  CliOptions alt;
  alt.env.push_back({"MVCS_CONFIG_GLOBAL", (h.root() / "alt-global").string()});
  EXPECT_EQ(h.run({"config", "--global", "user.email", "alt@example.com"}, alt).exit, 0);
  EXPECT_TRUE(contains(read_whole_file(h.root() / "alt-global"), "alt@example.com"));
  EXPECT_FALSE(contains(read_whole_file(h.home() / ".mvcsconfig"), "alt@example.com"));
  // --global works outside any repository.
  CliOptions elsewhere;
  elsewhere.cwd = "..";
  CliResult outside = h.run({"config", "--global", "user.name"}, elsewhere);
  EXPECT_EQ(outside.exit, 0) << outside.describe();
  EXPECT_EQ(outside.out, "Global\n");
}

TEST(CliBasicsTest, CommitIdentityComesFromConfigWhenEnvironmentIsUnset) {
  CliHarness h;
  h.init();
  CliOptions no_env;
  no_env.unset_env = {"MVCS_AUTHOR_NAME", "MVCS_AUTHOR_EMAIL"};  // MVCS_AUTHOR_DATE stays

  // No identity anywhere: refused with advice, nothing committed.
  CliResult none = h.run({"commit", "--allow-empty", "-m", "anon"}, no_env);
  EXPECT_EQ(none.exit, kExitError) << none.describe();
  EXPECT_TRUE(contains(none.err, "identity")) << none.describe();
  EXPECT_TRUE(contains(none.err, "user.name")) << none.describe();
  EXPECT_EQ(h.run({"log"}).exit, kExitError) << "a refused commit must not create one";

  // Global config only.
  ASSERT_EQ(h.run({"config", "--global", "user.name", "Global Person"}).exit, 0);
  ASSERT_EQ(h.run({"config", "--global", "user.email", "global@example.com"}).exit, 0);
  CliResult g = h.run({"commit", "--allow-empty", "-q", "-m", "global"}, no_env);
  ASSERT_EQ(g.exit, 0) << g.describe();
  Json c = h.log_json({"-n", "1"}).at(0);
  EXPECT_EQ(c.at("author").at("name").get<std::string>(), "Global Person");
  EXPECT_EQ(c.at("author").at("email").get<std::string>(), "global@example.com");
  EXPECT_EQ(c.at("committer").at("name").get<std::string>(), "Global Person");
  EXPECT_EQ(c.at("author").at("time").dump(), "1700000000") << "MVCS_AUTHOR_DATE still applies";

  // The repository's config overrides the global one, per key.
  ASSERT_EQ(h.run({"config", "user.name", "Repo Person"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "--allow-empty", "-q", "-m", "repo"}, no_env).exit, 0);
  c = h.log_json({"-n", "1"}).at(0);
  EXPECT_EQ(c.at("author").at("name").get<std::string>(), "Repo Person");
  EXPECT_EQ(c.at("author").at("email").get<std::string>(), "global@example.com");

  // The environment overrides both.
  CliOptions env_name;
  env_name.unset_env = {"MVCS_AUTHOR_EMAIL"};
  env_name.env = {{"MVCS_AUTHOR_NAME", "Env Person"}};
  ASSERT_EQ(h.run({"commit", "--allow-empty", "-q", "-m", "env"}, env_name).exit, 0);
  c = h.log_json({"-n", "1"}).at(0);
  EXPECT_EQ(c.at("author").at("name").get<std::string>(), "Env Person");
  EXPECT_EQ(c.at("author").at("email").get<std::string>(), "global@example.com");

  // Without MVCS_AUTHOR_DATE the time is now.
  CliOptions no_date = no_env;
  no_date.unset_env.push_back("MVCS_AUTHOR_DATE");
  long long before = (long long)time(nullptr);
  ASSERT_EQ(h.run({"commit", "--allow-empty", "-q", "-m", "now"}, no_date).exit, 0);
  c = h.log_json({"-n", "1"}).at(0);
  long long t = std::stoll(c.at("author").at("time").dump());
  EXPECT_GE(t, before - 5);
  EXPECT_LE(t, (long long)time(nullptr) + 5);
  // A bad MVCS_AUTHOR_DATE is an error.
  CliOptions bad_date;
  bad_date.env = {{"MVCS_AUTHOR_DATE", "yesterday-ish"}};
  CliResult bd = h.run({"commit", "--allow-empty", "-q", "-m", "bad date"}, bad_date);
  EXPECT_EQ(bd.exit, kExitError) << bd.describe();
  EXPECT_EQ(h.commit_ids().size(), 4u);
}

}  // namespace
}  // namespace mvcs::test
