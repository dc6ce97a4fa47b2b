// A merge keeps ours' file (issue 13, item 2): merged meshes are written in ours'
// layout, so that only the lines of elements the two sides' edits touched change, ours'
// vertex order stays and nothing else is reformatted; through `mvcs merge` and through
// `merge-file` (git's merge driver writes %A the same way). The edits are made to
// Blender's own OBJ export of spot, as an artist's tool writes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <set>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

struct ObjText {
  std::vector<std::string> lines;
  std::vector<size_t> vertex_lines;  // line index of each `v`
  std::string join() const {
    std::string s;
    for (size_t i = 0; i < lines.size(); ++i) s += lines[i] + (i + 1 < lines.size() ? "\n" : "");
    return s;
  }
};

ObjText obj_text(const std::string& bytes) {
  ObjText t;
  size_t start = 0;
  while (start <= bytes.size()) {
    size_t end = bytes.find('\n', start);
    if (end == std::string::npos) end = bytes.size();
    t.lines.push_back(bytes.substr(start, end - start));
    start = end + 1;
  }
  for (size_t i = 0; i < t.lines.size(); ++i)
    if (t.lines[i].rfind("v ", 0) == 0) t.vertex_lines.push_back(i);
  return t;
}

double coordinate(const std::string& v_line, int axis) {
  double c[3] = {0, 0, 0};
  std::sscanf(v_line.c_str(), "v %lf %lf %lf", &c[0], &c[1], &c[2]);
  return c[axis];
}

// The z of the vertex at `fraction` of the sorted z values.
double z_at(const ObjText& t, double fraction) {
  std::vector<double> z;
  for (size_t i : t.vertex_lines) z.push_back(coordinate(t.lines[i], 2));
  std::sort(z.begin(), z.end());
  return z[size_t(fraction * double(z.size() - 1))];
}

// Moves the vertices with z above `above` by dz, written as Blender does (%.6f).
ObjText moved_top(ObjText t, double above, double dz, std::vector<size_t>* changed) {
  for (size_t i : t.vertex_lines) {
    double x = coordinate(t.lines[i], 0), y = coordinate(t.lines[i], 1), z = coordinate(t.lines[i], 2);
    if (z <= above) continue;
    char buf[128];
    std::snprintf(buf, sizeof buf, "v %.6f %.6f %.6f", x, y, z + dz);
    t.lines[i] = buf;
    changed->push_back(i);
  }
  return t;
}

// Removes the faces whose first corner's vertex lies below `below` (a topology edit).
ObjText without_bottom_faces(ObjText t, double below) {
  std::vector<std::string> kept;
  for (const std::string& l : t.lines) {
    if (l.rfind("f ", 0) == 0) {
      size_t v = std::stoul(l.substr(2)) - 1;
      if (coordinate(t.lines[t.vertex_lines[v]], 2) < below) continue;
    }
    kept.push_back(l);
  }
  return obj_text([&] {
    ObjText k;
    k.lines = kept;
    return k.join();
  }());
}

struct Triple {
  std::string base, ours, theirs, expected;
  size_t theirs_lines = 0;
};

// Ours deletes faces at the bottom, theirs moves the top: the merge is ours' file with
// theirs' moved `v` lines, byte for byte.
Triple blender_triple() {
  const std::string base = read_whole_file(shared_data("exports/spot_blender.obj"));
  const ObjText b = obj_text(base);
  const ObjText o = without_bottom_faces(b, z_at(b, 0.05));
  std::vector<size_t> changed;
  const ObjText t = moved_top(b, z_at(b, 0.95), 0.05, &changed);
  ObjText e = o;
  // Ours removed only face lines, which all come after the vertices: line i of a `v` is
  // the same in both.
  for (size_t i : changed) e.lines[i] = t.lines[i];
  return {base, o.join(), t.join(), e.join(), changed.size()};
}

TEST(MergeLayout, MergeChangesOnlyTheLinesTheEditsTouched) {
  const Triple x = blender_triple();
  ASSERT_GT(x.theirs_lines, 50u);
  ASSERT_NE(x.ours, x.base);
  CliHarness h;
  h.init();
  h.write("spot.obj", x.base);
  h.must({"add", "spot.obj"});
  h.must({"commit", "-q", "-m", "base"});
  h.must({"branch", "other"});
  h.write("spot.obj", x.ours);
  h.must({"commit", "-q", "-a", "-m", "ours: bottom faces deleted"});
  h.must({"switch", "-q", "other"});
  h.write("spot.obj", x.theirs);
  h.must({"commit", "-q", "-a", "-m", "theirs: top moved"});
  h.must({"switch", "-q", "main"});
  CliResult m = h.run({"merge", "other"});
  ASSERT_EQ(m.exit, kExitOk) << m.describe();
  EXPECT_EQ(h.read("spot.obj"), x.expected) << "the merge rewrote lines neither side changed";
  EXPECT_TRUE(h.status_clean());
  // The merge commit holds exactly those bytes: they come back from the store.
  EXPECT_EQ(h.must({"show", "HEAD:spot.obj"}).out, x.expected);
  fs::remove(h.path("spot.obj"));
  h.must({"restore", "spot.obj"});
  EXPECT_EQ(h.read("spot.obj"), x.expected);
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST(MergeLayout, MergeFileAndTheGitDriverKeepOursFile) {
  const Triple x = blender_triple();
  CliHarness h;
  for (const char* name : {"base.obj", "ours.obj", "theirs.obj"})
    write_whole_file(h.io() / name, name[0] == 'b' ? x.base : name[0] == 'o' ? x.ours : x.theirs);
  h.must({"merge-file", (h.io() / "base.obj").string(), (h.io() / "ours.obj").string(),
          (h.io() / "theirs.obj").string(), "-o", (h.io() / "out.obj").string()});
  EXPECT_EQ(read_whole_file(h.io() / "out.obj"), x.expected);
  // git's driver: %O %A %B %P, the result written over %A (here without extensions).
  write_whole_file(h.io() / "A", x.ours);
  write_whole_file(h.io() / "O", x.base);
  write_whole_file(h.io() / "B", x.theirs);
  h.must({"merge-file", "--git-driver", (h.io() / "O").string(), (h.io() / "A").string(), (h.io() / "B").string(),
          "spot.obj"});
  EXPECT_EQ(read_whole_file(h.io() / "A"), x.expected);
}

// Taking theirs in a conflict keeps ours' vertex order and pools: no `vn` is duplicated.
TEST(MergeLayout, ConflictTakenFromTheirsKeepsOursOrderAndPools) {
  const fs::path d = shared_data("merges/blender-spot");
  const ObjText ours = obj_text(read_whole_file(d / "ours.obj"));
  const ObjText base = obj_text(read_whole_file(d / "base.obj"));
  std::vector<size_t> changed;
  CliHarness h;
  write_whole_file(h.io() / "theirs.obj", moved_top(base, z_at(base, 0.95), 0.05, &changed).join());
  CliResult r = h.run({"merge-file", "--theirs", (d / "base.obj").string(), (d / "ours.obj").string(),
                       (h.io() / "theirs.obj").string(), "-o", (h.io() / "out.obj").string()});
  ASSERT_NE(r.exit, kExitError) << r.describe();
  const ObjText out = obj_text(read_whole_file(h.io() / "out.obj"));
  auto count = [](const ObjText& t, const char* key) {
    return std::count_if(t.lines.begin(), t.lines.end(), [&](const std::string& l) { return l.rfind(key, 0) == 0; });
  };
  EXPECT_EQ(count(out, "v "), count(ours, "v "));
  std::set<std::string> normals;  // the distinct `vn` of ours and theirs (theirs' are base's)
  for (const ObjText* t : {&ours, &base})
    for (const std::string& l : t->lines)
      if (l.rfind("vn ", 0) == 0) normals.insert(l);
  EXPECT_LE(size_t(count(out, "vn ")), normals.size()) << "a normal both files have is written twice";
  // Ours' vertices keep their lines and order: only the ones theirs moved differ.
  size_t differ = 0;
  for (size_t k = 0; k < ours.vertex_lines.size(); ++k)
    differ += out.lines[out.vertex_lines[k]] != ours.lines[ours.vertex_lines[k]];
  EXPECT_LE(differ, changed.size());
}

}  // namespace
}  // namespace mvcs::test
