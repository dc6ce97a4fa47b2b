// `mvcs merge-file` end to end: merge_case.py's triples with known answers (apart and
// identical edits must equal expected.obj by mesh_equal.py, overlapping ones must
// conflict), with and without seams; git's merge-driver protocol with /usr/bin/git; errors.
#include <gtest/gtest.h>

#include "tests/commands/CliHarness.h"
#include "tests/commands/ConflictGroups.h"
#include "tests/commands/MergeCase.h"

namespace mvcs::test {
namespace {

struct CaseResult {
  CliResult merge;
  bool equal = false;  // out.obj equals expected.obj (apart, same)
};

CaseResult merge_case(CliHarness& h, const std::string& mesh, const std::string& e1, const std::string& e2, int seed,
                      Mode mode, bool seams) {
  fs::path dir = make_merge_case(h, mesh, e1, e2, seed, mode, seams);
  CaseResult r;
  r.merge = h.run({"merge-file", (dir / "base.obj").string(), (dir / "ours.obj").string(),
                   (dir / "theirs.obj").string(), "-o", (dir / "out.obj").string()});
  if (mode != Mode::Overlap && r.merge.exit == 0) {
    CliResult eq = h.run_program({python3(), shared_tool("mesh_equal.py").string(), (dir / "out.obj").string(),
                                  (dir / "expected.obj").string()});
    r.equal = eq.exit == 0;
    if (!r.equal) ADD_FAILURE() << dir.filename().string() << ": " << eq.out;
  }
  return r;
}

// Every pair of sculpt/delete/poke over the three meshes (three pairs each), every mode,
// with and without seams.
TEST(MergeFileQuality, MergeCasesMeetTheTargets) {
  CliHarness h;
  const std::vector<std::string> meshes{"c3d_suzanne.obj", "c3d_beetle.obj", "c3d_spot.obj"};
  const std::vector<std::string> edits{"sculpt", "delete", "poke"};
  for (size_t i = 0; i < meshes.size(); ++i)
    for (bool seams : {false, true})
      for (size_t j = 0; j < edits.size(); ++j) {
        const std::string& e1 = edits[j];
        const std::string& e2 = edits[(j + i) % edits.size()];
        int seed = int(1 + i + 3 * j);
        SCOPED_TRACE(meshes[i] + " " + e1 + "/" + e2 + (seams ? " seams" : ""));
        CaseResult apart = merge_case(h, meshes[i], e1, e2, seed, Mode::Apart, seams);
        EXPECT_EQ(apart.merge.exit, kExitOk) << apart.merge.describe();
        EXPECT_TRUE(apart.equal);
        CaseResult same = merge_case(h, meshes[i], e1, e1, seed, Mode::Same, seams);
        EXPECT_EQ(same.merge.exit, kExitOk) << same.merge.describe();
        EXPECT_TRUE(same.equal);
        CaseResult overlap = merge_case(h, meshes[i], e1, e2, seed, Mode::Overlap, seams);
        EXPECT_EQ(overlap.merge.exit, kExitNo) << "an overlap must conflict, never merge silently\n"
                                               << overlap.merge.describe();
        EXPECT_TRUE(contains(overlap.merge.out, "CONFLICT 1")) << overlap.merge.out;
      }
}

TEST(MergeFile, ConflictsAreListedAndOutIsWritten) {
  CliHarness h;
  fs::path dir = h.io() / "c";
  CliResult g = h.run_program({python3(), shared_tool("merge_case.py").string(),
                               shared_data("meshes/c3d_suzanne.obj").string(), dir.string(), "delete", "sculpt", "3",
                               "--overlap"});
  ASSERT_EQ(g.exit, 0) << g.describe();
  auto args = [&](std::vector<std::string> extra) {
    std::vector<std::string> a{"merge-file", (dir / "base.obj").string(), (dir / "ours.obj").string(),
                               (dir / "theirs.obj").string(), "-o", (dir / "out.obj").string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  CliResult r = h.run(args({"--json"}));
  ASSERT_EQ(r.exit, kExitNo) << r.describe();
  Json j = Json::parse(r.out);
  EXPECT_FALSE(j.at("clean").get<bool>());
  ASSERT_GE(j.at("conflicts").size(), 1u);
  Json c = j.at("conflicts").at(0);
  EXPECT_EQ(c.at("number").get<double>(), 1);
  EXPECT_GT(c.at("base_faces").get<double>(), 0);
  EXPECT_GT(c.at("ours_faces").get<double>() + c.at("theirs_faces").get<double>(), 0);
  EXPECT_EQ(c.at("box_min").size(), 3u);
  EXPECT_LE(c.at("box_min").at(0).get<double>(), c.at("box_max").at(0).get<double>());
  EXPECT_EQ(c.at("taken").get<std::string>(), "ours");
  // Both sides of each conflict, in its groups: without theirs' side, with nothing else
  // changed, that is ours itself.
  const std::string out = read_whole_file(dir / "out.obj");
  EXPECT_TRUE(contains(out, "\ng mvcs-conflict-1-ours\n")) << "conflict groups";
  EXPECT_TRUE(contains(out, "\ng mvcs-conflict-1-theirs\n")) << "conflict groups";
  write_whole_file(dir / "out-ours.obj", used_geometry(without_side(out, "theirs")));
  write_whole_file(dir / "ours-used.obj", used_geometry(read_whole_file(dir / "ours.obj")));
  CliResult eq = h.run_program({python3(), shared_tool("mesh_equal.py").string(), (dir / "out-ours.obj").string(),
                                (dir / "ours-used.obj").string()});
  EXPECT_EQ(eq.exit, 0) << eq.out;
  CliResult t = h.run(args({"--theirs"}));
  EXPECT_EQ(t.exit, kExitNo);
  EXPECT_TRUE(contains(t.out, "took theirs")) << t.out;
  eq = h.run_program({python3(), shared_tool("mesh_equal.py").string(), (dir / "out.obj").string(),
                      (dir / "theirs.obj").string()});
  EXPECT_EQ(eq.exit, 0) << eq.out;
  // Other formats: OFF in, OFF out.
  h.copy_shared("meshes/igl_cube.off", "cube.off");
  CliResult same = h.run({"merge-file", "cube.off", "cube.off", "cube.off", "-o", "merged.off"});
  EXPECT_EQ(same.exit, kExitOk) << same.describe();
  // Unchanged sides give base back, in base's element order.
  eq = h.run_program({python3(), shared_tool("mesh_equal.py").string(), h.path("merged.off").string(),
                      h.path("cube.off").string(), "--exact-order"});
  EXPECT_EQ(eq.exit, 0) << eq.out;
  EXPECT_TRUE(read_whole_file(h.path("merged.off")).starts_with("OFF\n"));
}

TEST(MergeFile, ErrorsExitTwo) {
  CliHarness h;
  h.copy_shared("meshes/c3d_suzanne.obj", "a.obj");
  write_whole_file(h.path("bad.obj"), "v 0 0 0\nv 1 0 0\nf 1 2 9\n");
  CliResult bad = h.run({"merge-file", "a.obj", "bad.obj", "a.obj", "-o", "out.obj"});
  EXPECT_EQ(bad.exit, kExitError);
  EXPECT_TRUE(contains(bad.err, "bad.obj:3")) << bad.err;
  EXPECT_FALSE(fs::exists(h.path("out.obj")));
  EXPECT_EQ(h.run({"merge-file", "a.obj", "a.obj", "a.obj"}).exit, kExitError) << "-o is required";
  EXPECT_EQ(h.run({"merge-file", "a.obj", "a.obj", "-o", "out.obj"}).exit, kExitError);
  EXPECT_EQ(h.run({"merge-file", "a.obj", "missing.obj", "a.obj", "-o", "out.obj"}).exit, kExitError);
  EXPECT_EQ(h.run({"merge-file", "--git-driver", "a.obj"}).exit, kExitError);
  EXPECT_EQ(h.run({"merge-file", "a.obj", "a.obj", "a.obj", "-o", "out.obj"}).exit, kExitOk);
}

// git merges .obj files through `mvcs merge-file --git-driver %O %A %B %P`.
TEST(MergeFile, GitMergeDriver) {
  CliHarness h;
  auto git = [&](const std::vector<std::string>& args) {
    std::vector<std::string> argv{"/usr/bin/git", "-c", "user.name=T", "-c", "user.email=t@example.com"};
    argv.insert(argv.end(), args.begin(), args.end());
    return h.run_program(argv);
  };
  auto make_case = [&](const std::string& name, const std::vector<std::string>& flags) {
    std::vector<std::string> gen{python3(), shared_tool("merge_case.py").string(),
                                 shared_data("meshes/c3d_beetle.obj").string(), (h.io() / name).string(), "poke",
                                 "delete", "2"};
    gen.insert(gen.end(), flags.begin(), flags.end());
    CliResult g = h.run_program(gen);
    EXPECT_EQ(g.exit, 0) << g.describe();
    return h.io() / name;
  };
  fs::path clean = make_case("clean", {"--seams"}), conflict = make_case("conflict", {"--overlap"});
  ASSERT_EQ(git({"init", "-q", "-b", "main"}).exit, 0);
  write_whole_file(h.path(".gitattributes"), "*.obj merge=mesh\n");
  ASSERT_EQ(git({"config", "merge.mesh.name", "mvcs mesh merge"}).exit, 0);
  ASSERT_EQ(git({"config", "merge.mesh.driver", std::string(MVCS_BINARY) + " merge-file --git-driver %O %A %B %P"}).exit, 0);
  // Two paths: one merges cleanly, the other conflicts.
  fs::copy_file(clean / "base.obj", h.path("part.obj"));
  fs::copy_file(conflict / "base.obj", h.path("other.obj"));
  ASSERT_EQ(git({"add", "-A"}).exit, 0);
  ASSERT_EQ(git({"commit", "-q", "-m", "base"}).exit, 0);
  ASSERT_EQ(git({"checkout", "-q", "-b", "theirs"}).exit, 0);
  fs::copy_file(clean / "theirs.obj", h.path("part.obj"), fs::copy_options::overwrite_existing);
  ASSERT_EQ(git({"commit", "-q", "-am", "theirs"}).exit, 0);
  ASSERT_EQ(git({"checkout", "-q", "main"}).exit, 0);
  fs::copy_file(clean / "ours.obj", h.path("part.obj"), fs::copy_options::overwrite_existing);
  ASSERT_EQ(git({"commit", "-q", "-am", "ours"}).exit, 0);
  CliResult m = git({"merge", "-q", "--no-edit", "theirs"});
  EXPECT_EQ(m.exit, 0) << m.describe();
  CliResult eq = h.run_program({python3(), shared_tool("mesh_equal.py").string(), h.path("part.obj").string(),
                                (clean / "expected.obj").string()});
  EXPECT_EQ(eq.exit, 0) << eq.out;
  EXPECT_EQ(git({"status", "--porcelain"}).out, "");

  // A conflicting merge: git stops, the file shows both sides of the conflict (ours once
  // theirs' side is deleted), and is unmerged.
  ASSERT_EQ(git({"checkout", "-q", "-b", "theirs2"}).exit, 0);
  fs::copy_file(conflict / "theirs.obj", h.path("other.obj"), fs::copy_options::overwrite_existing);
  ASSERT_EQ(git({"commit", "-q", "-am", "theirs2"}).exit, 0);
  ASSERT_EQ(git({"checkout", "-q", "main"}).exit, 0);
  fs::copy_file(conflict / "ours.obj", h.path("other.obj"), fs::copy_options::overwrite_existing);
  ASSERT_EQ(git({"commit", "-q", "-am", "ours2"}).exit, 0);
  CliResult c = git({"merge", "--no-edit", "theirs2"});
  EXPECT_NE(c.exit, 0) << c.describe();
  EXPECT_TRUE(contains(c.out, "CONFLICT 1 in other.obj")) << c.out;
  EXPECT_TRUE(contains(git({"status", "--porcelain"}).out, "UU other.obj"));
  write_whole_file(h.io() / "other-ours.obj", used_geometry(without_side(read_whole_file(h.path("other.obj")), "theirs")));
  write_whole_file(h.io() / "ours-used.obj", used_geometry(read_whole_file(conflict / "ours.obj")));
  eq = h.run_program({python3(), shared_tool("mesh_equal.py").string(), (h.io() / "other-ours.obj").string(),
                      (h.io() / "ours-used.obj").string()});
  EXPECT_EQ(eq.exit, 0) << eq.out;
}

}  // namespace
}  // namespace mvcs::test
