// A merge keeps ours' file (issue 13, item 2): merged meshes are written in ours'
// layout, so that only the lines of elements the two sides' edits touched change, ours'
// vertex order stays and nothing else is reformatted; through `mvcs merge` and through
// `merge-file` (git's merge driver writes %A the same way). The edits are made to
// Blender's own OBJ export of spot, as an artist's tool writes it.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <cstdio>
#include <set>
#include <sstream>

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

// The lines `after` has that `before` does not, by diff(1)'s longest common subsequence.
std::vector<std::string> added_lines(CliHarness& h, const fs::path& before, const fs::path& after) {
  CliResult d = h.run_program({"/usr/bin/diff", before.string(), after.string()});
  EXPECT_LE(d.exit, 1) << d.describe();
  std::vector<std::string> out;
  for (const std::string& l : split_lines(d.out))
    if (l.rfind("> ", 0) == 0) out.push_back(l.substr(2));
  return out;
}

// Issue 13's "done when": both Blender-edited merges of ../shared/data/merges merge
// cleanly through the repository, and the merge changes no line outside the edited
// regions: a changed `v` line is a vertex theirs moved (ours' order kept, so at its own
// line), a changed `f` line a face at such a vertex or next to one (where Blender's
// normals changed with the move), at a vertex ours moved, or one whose normals theirs
// changed beyond the tolerance; `vn` lines only the new normals of those faces, appended.
TEST(MergeLayout, BlenderMergesChangeOnlyTheEditedRegions) {
  for (const char* name : {"blender-spot", "blender-noise-spot"}) {
    SCOPED_TRACE(name);
    const fs::path d = shared_data(std::string("merges/") + name);
    CliHarness h;
    h.init();
    h.copy_in(d / "base.obj", "spot.obj");
    h.must({"add", "spot.obj"});
    h.must({"commit", "-q", "-m", "base"});
    h.must({"branch", "other"});
    h.copy_in(d / "ours.obj", "spot.obj");
    h.must({"commit", "-q", "-a", "-m", "ours"});
    h.must({"switch", "-q", "other"});
    h.copy_in(d / "theirs.obj", "spot.obj");
    h.must({"commit", "-q", "-a", "-m", "theirs"});
    h.must({"switch", "-q", "main"});
    CliResult m = h.run({"merge", "other"});
    ASSERT_EQ(m.exit, kExitOk) << m.describe();

    const ObjText base = obj_text(read_whole_file(d / "base.obj")), theirs = obj_text(read_whole_file(d / "theirs.obj"));
    const ObjText ours = obj_text(read_whole_file(d / "ours.obj")), merged = obj_text(h.read("spot.obj"));
    std::set<std::string> moved;  // theirs' moved vertices, as theirs writes them
    ASSERT_EQ(base.vertex_lines.size(), theirs.vertex_lines.size());
    for (size_t k = 0; k < base.vertex_lines.size(); ++k)
      if (base.lines[base.vertex_lines[k]] != theirs.lines[theirs.vertex_lines[k]])
        moved.insert(theirs.lines[theirs.vertex_lines[k]]);
    ASSERT_GT(moved.size(), 100u);
    ASSERT_EQ(merged.vertex_lines.size(), ours.vertex_lines.size());
    auto corners_of = [](const std::string& f_line) {
      std::vector<size_t> c;
      std::istringstream in(f_line.substr(2));
      for (std::string t; in >> t;) c.push_back(std::stoul(t) - 1);
      return c;
    };
    std::set<size_t> near;  // merged vertices theirs moved, and their neighbours
    for (const std::string& l : merged.lines) {
      if (l.rfind("f ", 0) != 0) continue;
      std::vector<size_t> c = corners_of(l);
      bool at_moved = false;
      for (size_t x : c) at_moved = at_moved || moved.count(merged.lines[merged.vertex_lines[x]]);
      if (at_moved) near.insert(c.begin(), c.end());
    }
    // Faces of base whose corner normals theirs changed beyond merge.normalTolerance,
    // by their corners' positions.
    auto vn_lines = [](const ObjText& t) {
      std::vector<std::string> normals;
      for (const std::string& l : t.lines)
        if (l.rfind("vn ", 0) == 0) normals.push_back(l);
      return normals;
    };
    const std::vector<std::string> base_vn = vn_lines(base), theirs_vn = vn_lines(theirs);
    auto face_key = [&](const ObjText& t, const std::vector<size_t>& c) {
      std::vector<std::string> k;
      for (size_t x : c) k.push_back(t.lines[t.vertex_lines[x]]);
      std::sort(k.begin(), k.end());
      return k;
    };
    auto normals_of = [](const std::string& f_line, const std::vector<std::string>& vn) {
      std::vector<std::array<double, 3>> out;
      std::istringstream in(f_line.substr(2));
      for (std::string t; in >> t;) {
        std::array<double, 3> n{0, 0, 0};
        if (size_t slash = t.rfind('/'); slash != std::string::npos)
          std::sscanf(vn[std::stoul(t.substr(slash + 1)) - 1].c_str(), "vn %lf %lf %lf", &n[0], &n[1], &n[2]);
        out.push_back(n);
      }
      return out;
    };
    std::map<std::vector<std::string>, std::vector<std::array<double, 3>>> base_faces;
    for (const std::string& l : base.lines)
      if (l.rfind("f ", 0) == 0) base_faces[face_key(base, corners_of(l))] = normals_of(l, base_vn);
    std::set<std::vector<std::string>> renormalled;
    for (const std::string& l : theirs.lines) {
      if (l.rfind("f ", 0) != 0) continue;
      const auto key = face_key(theirs, corners_of(l));
      auto b = base_faces.find(key);
      if (b == base_faces.end()) continue;
      auto n = normals_of(l, theirs_vn);
      std::sort(n.begin(), n.end());
      auto m = b->second;
      std::sort(m.begin(), m.end());
      for (size_t k = 0; k < n.size() && k < m.size(); ++k)
        for (int i = 0; i < 3; ++i)
          if (std::abs(n[k][i] - m[k][i]) > 1e-3) renormalled.insert(key);
    }
    // A face at a vertex ours moved takes theirs' new normals there: ours' edit region.
    std::set<std::string> base_positions;
    for (size_t i : base.vertex_lines) base_positions.insert(base.lines[i]);
    size_t v = 0, f = 0, vn = 0, other = 0;
    for (const std::string& l : added_lines(h, d / "ours.obj", h.path("spot.obj"))) {
      if (l.rfind("v ", 0) == 0) {
        ++v;
        EXPECT_TRUE(moved.count(l)) << "a vertex neither side moved was rewritten: " << l;
      } else if (l.rfind("f ", 0) == 0) {
        ++f;
        bool touches = renormalled.count(face_key(merged, corners_of(l))) > 0;
        for (size_t x : corners_of(l)) touches = touches || near.count(x);
        for (size_t x : corners_of(l)) touches = touches || !base_positions.count(merged.lines[merged.vertex_lines[x]]);
        EXPECT_TRUE(touches) << "a face away from both sides' edits was rewritten: " << l;
      } else if (l.rfind("vn ", 0) == 0) {
        ++vn;
      } else {
        ++other;  // statements the faces theirs changed need (Blender's `o`, `s`)
      }
    }
    EXPECT_GE(v + 10, moved.size());
    EXPECT_LE(vn, 3 * f) << "normals appended beyond the changed faces' corners";
    EXPECT_LE(other, 2u);
    // Ours' vertex order: every `v` line of ours is at its index, moved or not.
    size_t same = 0;
    for (size_t k = 0; k < ours.vertex_lines.size(); ++k)
      same += merged.lines[merged.vertex_lines[k]] == ours.lines[ours.vertex_lines[k]];
    EXPECT_EQ(same + v, ours.vertex_lines.size());
    EXPECT_TRUE(h.status_clean());
    EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
  }
}

}  // namespace
}  // namespace mvcs::test
