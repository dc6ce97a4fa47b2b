// End-to-end against git: the same scenario through `git` (on a text file) and `mvcs` (on
// a mesh from shared/data/meshes), so a test can compare the shape of the two outputs
// and the exit codes.
//
//   GitTwin t;                      // two sandboxes: git's (branch main) and mvcs's
//   t.commit(1, "first");            // version 1 of shape.txt / shape.obj, in both
//   auto [g, m] = t.both({"log", "--oneline"});
//   EXPECT_EQ(shape(g.out), shape(m.out));
//
// Both sides get the same author, email and dates, so after shape() (ids and the two file
// names made alike) many outputs are equal line for line.
#pragma once

#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "tests/commands/GitSandbox.h"

namespace mvcs::test {

// `text` with object ids (7 to 64 hex digits) written ID and the two sides' file names
// (shape.txt, shape.obj; pic.png stays as it is) written shape.F.
inline std::string shape(const std::string& text) {
  static const std::regex id("\\b[0-9a-f]{7,64}\\b"), file("shape\\.(txt|obj)");
  return std::regex_replace(std::regex_replace(text, id, "ID"), file, "shape.F");
}

class GitTwin {
 public:
  GitTwin() { m.init(); }

  // git in its sandbox, with the harness's identity and date (or `date`, Unix seconds);
  // an editor that fails unless `o` names one.
  CliResult git(const std::vector<std::string>& args, CliOptions o = {}, int64_t date = 1700000000,
                const std::string& author = kAuthorName) {
    return git_.run(args, git_.with_git_env(std::move(o), date, author, "false"));
  }
  CliResult mvcs(const std::vector<std::string>& args, CliOptions o = {}, int64_t date = 1700000000,
                 const std::string& author = kAuthorName) {
    o.env.insert(o.env.begin(), {{"MVCS_AUTHOR_NAME", author}, {"MVCS_AUTHOR_DATE", "@" + std::to_string(date) + " +0000"}});
    return m.run(args, o);
  }
  // The same command in both; "git" first.
  std::pair<CliResult, CliResult> both(const std::vector<std::string>& args, const CliOptions& o = {}) {
    return {git(args, o), mvcs(args, o)};
  }

  // Runs ARGS in both; both must succeed.
  void in_both(const std::vector<std::string>& args) {
    auto [g, m] = both(args);
    ASSERT_EQ(g.exit, 0) << g.describe();
    ASSERT_EQ(m.exit, 0) << m.describe();
  }

  // An editor script NAME in `h`'s io/ that keeps the file it was given (seen_by_editor())
  // and writes MESSAGE (a printf format) as the message: for GIT_EDITOR and MVCS_EDITOR.
  static std::string editor_script(CliHarness& h, const std::string& name, const std::string& message) {
    fs::path script = h.io() / name, save = h.io() / (name + ".seen");
    write_whole_file(script, "#!/bin/sh\ncp \"$1\" '" + save.string() + "'\nprintf '" + message + "' > \"$1\"\n");
    fs::permissions(script, fs::perms::owner_all);
    return script.string();
  }
  static std::string seen_by_editor(CliHarness& h, const std::string& name) {
    return read_whole_file(h.io() / (name + ".seen"));
  }

  // Runs ARGS in both: git succeeds, mvcs exits as git did, and the outputs are equal
  // after shape().
  void expect_same(const std::vector<std::string>& args) {
    auto [g, m] = both(args);
    EXPECT_EQ(g.exit, 0) << g.describe();
    EXPECT_EQ(m.exit, g.exit) << m.describe();
    EXPECT_EQ(shape(m.out), shape(g.out)) << "git:\n" << g.out << "\nmvcs:\n" << m.out;
  }

  // Version `v` (0: the original) of the tracked file on both sides: git's text has v+1
  // lines, the mesh has vertex v moved.
  void write_version(int v) {
    std::string text;
    for (int i = 0; i <= v; ++i) text += "line " + std::to_string(i) + "\n";
    g.write("shape.txt", text);
    m.write("shape.obj", mesh_version(v));
  }
  static std::string mesh_version(int v) {
    std::string mesh = read_whole_file(shared_data("meshes/c3d_suzanne.obj")), out;
    std::istringstream in(mesh);
    int vertex = 0;
    for (std::string line; std::getline(in, line);) {
      if (line.rfind("v ", 0) == 0 && v > 0 && vertex++ == v)
        line = "v " + std::to_string(v) + ".5 0.25 -1";
      out += line + "\n";
    }
    return out;
  }
  // Writes version `v` and commits it in both, by `author` at `date`.
  void commit(int v, const std::string& message, int64_t date = 1700000000, const std::string& author = kAuthorName) {
    write_version(v);
    EXPECT_EQ(git({"add", "shape.txt"}).exit, 0);
    CliResult r = git({"commit", "-q", "-m", message}, {}, date, author);
    EXPECT_EQ(r.exit, 0) << r.describe();
    EXPECT_EQ(mvcs({"add", "shape.obj"}).exit, 0);
    r = mvcs({"commit", "-q", "-m", message}, {}, date, author);
    EXPECT_EQ(r.exit, 0) << r.describe();
  }
  // The same bytes, under the same name, in both work trees.
  void write_both(const std::string& rel, const std::string& bytes) {
    g.write(rel, bytes);
    m.write(rel, bytes);
  }

  CliHarness m, g;

 private:
  GitSandbox git_{g, true};  // after g: it runs `git init` in g's work tree
};

}  // namespace mvcs::test
