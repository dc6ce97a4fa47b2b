// Issue 13, attribute noise, end to end: the Blender-edited merges in ../shared/data/merges
// merge cleanly; merge.normalTolerance / merge.uvTolerance in the repository's config are
// what `merge`, `merge-file` and `diff` use (defaults outside a repository, a bad value is
// an error naming the key); `diff --ignore-attributes` reports geometry and topology only.
#include <gtest/gtest.h>

#include "tests/commands/CliHarness.h"
#include "tests/commands/ConflictGroups.h"

namespace mvcs::test {
namespace {

fs::path merges(const std::string& name) { return shared_dir() / "data/merges" / name; }

std::vector<std::string> merge_file_args(const fs::path& dir, const fs::path& out) {
  return {"merge-file", (dir / "base.obj").string(), (dir / "ours.obj").string(), (dir / "theirs.obj").string(),
          "-o", out.string()};
}

TEST(AttributeNoise, BlenderMergesAreClean) {
  CliHarness h;
  for (const char* name : {"blender-spot", "blender-noise-spot"}) {
    SCOPED_TRACE(name);
    fs::path out = h.io() / (std::string(name) + ".obj");
    CliResult r = h.run(merge_file_args(merges(name), out));
    EXPECT_EQ(r.exit, kExitOk) << r.describe();
    EXPECT_TRUE(contains(r.out, "merged cleanly")) << r.out;
    EXPECT_FALSE(contains(r.out, "CONFLICT")) << r.out;
    // As many faces as ours (spot's extrusion in blender-spot; no face twice).
    size_t merged = 0, ours = 0;
    for (const std::string& l : split_lines(read_whole_file(out))) merged += l.rfind("f ", 0) == 0;
    for (const std::string& l : split_lines(read_whole_file(merges(name) / "ours.obj"))) ours += l.rfind("f ", 0) == 0;
    EXPECT_EQ(merged, ours);
  }
}

// A triangle pair whose normals each side shifts a little, differently: no edit at the
// default tolerance (1e-3), a conflict at 1e-4.
void write_normal_triple(const fs::path& dir) {
  const std::string mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  const std::string faces = "f 1//1 2//1 3//1\nf 2//1 4//1 3//1\n";
  write_whole_file(dir / "base.obj", mesh + "vn 0 0 1\n" + faces);
  write_whole_file(dir / "ours.obj", mesh + "vn 0.0005 0 1\n" + faces);
  write_whole_file(dir / "theirs.obj", mesh + "vn -0.0004 0 1\n" + faces);
}

TEST(AttributeNoise, MergeToleranceComesFromTheRepositoryConfig) {
  CliHarness h;
  write_normal_triple(h.io());
  // Outside any repository: the defaults.
  CliOptions in_io;
  in_io.cwd = "../io";
  CliResult outside = h.run(merge_file_args(h.io(), h.io() / "out.obj"), in_io);
  EXPECT_EQ(outside.exit, kExitOk) << outside.describe();
  h.init();
  h.must({"config", "merge.normalTolerance", "1e-4"});
  CliResult inside = h.run(merge_file_args(h.io(), h.io() / "out.obj"));
  EXPECT_EQ(inside.exit, kExitNo) << inside.describe();
  EXPECT_TRUE(contains(inside.out, "CONFLICT 1")) << inside.out;
  // Every face replaced by both sides, differently: the file shows both versions, one
  // in each side's conflict group (never both applied).
  auto faces_in = [](const std::string& obj) {
    size_t n = 0;
    for (const std::string& l : split_lines(obj)) n += l.rfind("f ", 0) == 0;
    return n;
  };
  const std::string out = read_whole_file(h.io() / "out.obj");
  EXPECT_EQ(faces_in(out), 4u);
  EXPECT_EQ(faces_in(without_side(out, "theirs")), 2u);
  h.must({"config", "merge.normalTolerance", "0.01"});
  EXPECT_EQ(h.run(merge_file_args(h.io(), h.io() / "out.obj")).exit, kExitOk);
  h.must({"config", "merge.uvTolerance", "-1"});
  CliResult bad = h.run(merge_file_args(h.io(), h.io() / "out.obj"));
  EXPECT_EQ(bad.exit, kExitError) << bad.describe();
  EXPECT_TRUE(contains(bad.err, "merge.uvtolerance")) << bad.err;
  EXPECT_TRUE(contains(bad.err, "config")) << bad.err;
}

TEST(AttributeNoise, RepositoryMergeUsesTheConfiguredTolerance) {
  for (const char* tolerance : {"", "1e-4"}) {
    SCOPED_TRACE(tolerance);
    CliHarness h;
    h.init();
    write_normal_triple(h.io());
    if (*tolerance) h.must({"config", "merge.normalTolerance", tolerance});
    h.copy_in(h.io() / "base.obj", "q.obj");
    h.must({"add", "q.obj"});
    h.must({"commit", "-q", "-m", "base"});
    h.must({"branch", "other"});
    h.copy_in(h.io() / "ours.obj", "q.obj");
    h.must({"commit", "-q", "-a", "-m", "ours"});
    h.must({"switch", "-q", "other"});
    h.copy_in(h.io() / "theirs.obj", "q.obj");
    h.must({"commit", "-q", "-a", "-m", "theirs"});
    h.must({"switch", "-q", "main"});
    CliResult m = h.run({"merge", "other"});
    EXPECT_EQ(m.exit, *tolerance ? kExitNo : kExitOk) << m.describe();
  }
}

TEST(AttributeNoise, DiffIgnoreAttributesReportsGeometryAndTopologyOnly) {
  CliHarness h;
  h.init();
  const std::string mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  const std::string faces = "f 1//1 2//1 3//1\nf 2//1 4//1 3//1\n";
  h.write("q.obj", mesh + "vn 0 0 1\n" + faces);
  h.must({"add", "q.obj"});
  h.must({"commit", "-q", "-m", "base"});
  h.write("q.obj", mesh + "vn 0 0.6 0.8\n" + faces);  // normals only
  CliResult plain = h.run({"diff"});
  EXPECT_EQ(plain.exit, kExitNo) << plain.describe();
  EXPECT_TRUE(contains(plain.out, "2 faces with new attributes")) << plain.out;
  CliResult ignored = h.run({"diff", "--ignore-attributes"});
  EXPECT_EQ(ignored.exit, kExitOk) << ignored.describe();
  EXPECT_EQ(ignored.out, "");
  Json j = Json::parse(h.run({"diff", "--ignore-attributes", "--json"}).out);
  EXPECT_EQ(j.at("files").size(), 0u);
  h.write("other.obj", mesh + "vn 0 0 1\n" + faces);
  EXPECT_EQ(h.run({"diff", "--no-index", "--ignore-attributes", h.path("other.obj").string(), h.path("q.obj").string()}).exit,
            kExitOk);
  EXPECT_EQ(h.run({"diff", "--no-index", h.path("other.obj").string(), h.path("q.obj").string()}).exit, kExitNo);
  fs::remove(h.path("other.obj"));
  // A move with it: the move is reported, the normals are not.
  h.write("q.obj", "v 0 0 0.5\nv 1 0 0\nv 0 1 0\nv 1 1 0\nvn 0 0.6 0.8\n" + faces);
  CliResult moved = h.run({"diff", "--ignore-attributes"});
  EXPECT_EQ(moved.exit, kExitNo) << moved.describe();
  EXPECT_TRUE(contains(moved.out, "1 vertex moved")) << moved.out;
  EXPECT_FALSE(contains(moved.out, "attributes")) << moved.out;
  Json mj = Json::parse(h.run({"diff", "--ignore-attributes", "--json"}).out);
  ASSERT_EQ(mj.at("files").size(), 1u);
  EXPECT_EQ(mj.at("files").at(0).at("faces_attributes_changed").size(), 0u);
  EXPECT_TRUE(contains(h.must({"diff", "--help"}).out, "--ignore-attributes"));
}

// Within the tolerance, a normal's change counts for the lists but makes no region.
TEST(AttributeNoise, DiffRegionsPassOverNormalNoise) {
  CliHarness h;
  const std::string mesh = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  const std::string faces = "f 1//1 2//1 3//1\nf 2//1 4//1 3//1\n";
  h.write("a.obj", mesh + "vn 0 0 1\n" + faces);
  h.write("b.obj", mesh + "vn 0.0001 0 1\n" + faces);
  CliResult r = h.run({"diff", "--no-index", h.path("a.obj").string(), h.path("b.obj").string()});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.out, "2 faces with new attributes, 0 regions")) << r.out;
}

}  // namespace
}  // namespace mvcs::test
