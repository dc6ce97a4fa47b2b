// The three-way picture on merge_case.py triples of a shared mesh: ours' edits in ours'
// colour, theirs' in theirs', yellow exactly when there are conflicts, close-ups for
// small edits on a big mesh, and bad labels refused.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/MeshFile.h"
#include "core/geometry/MeshBuilder.h"
#include "core/geometry/Polygon.h"
#include "core/merge/MeshMerge.h"
#include "core/render/ThreeWayPicture.h"
#include "tests/core/render/PaletteCounts.h"
#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::core::render {
namespace {

using test::CliHarness;

struct Triple {
  Mesh base, ours, theirs;
};

// merge_case.py IN OUTDIR EDIT_OURS EDIT_THEIRS SEED [flags], read back.
Triple merge_case(CliHarness& h, const std::string& mesh, const std::string& e1, const std::string& e2, int seed,
                  const std::string& flag = "") {
  std::filesystem::path dir = h.io() / (mesh + e1 + e2 + std::to_string(seed) + flag);
  std::vector<std::string> argv{test::python3(), test::shared_tool("merge_case.py").string(),
                                test::shared_data("meshes/" + mesh).string(), dir.string(), e1, e2, std::to_string(seed)};
  if (!flag.empty()) argv.push_back(flag);
  test::CliResult g = h.run_program(argv);
  EXPECT_EQ(g.exit, 0) << g.describe();
  return {test::load_mesh(dir / "base.obj"), test::load_mesh(dir / "ours.obj"), test::load_mesh(dir / "theirs.obj")};
}

using test::count_hues;
using test::Hue;

// Pixels of each palette hue outside the labels, in rows [y0, y1).
struct Picture {
  Image image;
  std::vector<TextBox> texts;
};
Picture draw(const Mesh& base, const Mesh& ours, const Mesh& theirs, const merge::MergeResult& r,
             RenderOptions o = RenderOptions{}) {
  Picture p;
  o.text_boxes = &p.texts;
  p.image = render_three_way(base, ours, theirs, r, o);
  return p;
}
std::map<Hue, size_t> count_tints(const Picture& p, int y0 = 0, int y1 = -1) {
  return count_hues(p.image, p.texts, test::kThreeWayHues, y0, y1);
}

TEST(ThreeWayPicture, EachSideInItsOwnColourAndNoYellowWithoutConflicts) {
  CliHarness h;
  Triple t = merge_case(h, "c3d_spot.obj", "poke", "delete", 3);
  merge::MergeResult r = merge::merge_meshes(t.base, t.ours, t.theirs);
  ASSERT_TRUE(r.clean());
  Picture p = draw(t.base, t.ours, t.theirs, r);
  EXPECT_EQ(p.image.width, 1024);
  EXPECT_EQ(p.image.height, 768);
  auto n = count_tints(p);
  EXPECT_GT(n[Hue::Ours], 600u) << "ours' replaced and added faces, on base, ours and merged";
  EXPECT_GT(n[Hue::Theirs], 300u) << "theirs' deleted faces, on base";
  EXPECT_EQ(n[Hue::Conflict], 0u) << "no conflicts, no yellow";
  EXPECT_EQ(test::texts_with(p.texts, "conflict:"), 0u) << "and no legend line for them";
  // Theirs sculpts: its moves in its colour, and ours' poke stays ours'.
  Triple s = merge_case(h, "c3d_spot.obj", "poke", "sculpt", 4);
  merge::MergeResult rs = merge::merge_meshes(s.base, s.ours, s.theirs);
  ASSERT_TRUE(rs.clean());
  Picture ps = draw(s.base, s.ours, s.theirs, rs);
  auto ns = count_tints(ps);
  EXPECT_GT(ns[Hue::Theirs], 300u);
  EXPECT_GT(ns[Hue::Ours], 300u);
  EXPECT_EQ(ns[Hue::Conflict], 0u);
}

TEST(ThreeWayPicture, ConflictsAreYellowOnAllPanels) {
  CliHarness h;
  Triple t = merge_case(h, "c3d_spot.obj", "delete", "poke", 3, "--overlap");
  merge::MergeResult r = merge::merge_meshes(t.base, t.ours, t.theirs);
  ASSERT_FALSE(r.clean());
  Picture p = draw(t.base, t.ours, t.theirs, r);
  // Four panels left to right: yellow in each quarter of the width.
  size_t quarter[4] = {0, 0, 0, 0};
  for (int q = 0; q < 4; ++q) {
    Image slice = p.image;
    for (int y = 0; y < slice.height; ++y)
      for (int x = 0; x < slice.width; ++x)
        if (x * 4 / slice.width != q) slice.set(x, y, kBackgroundWhite);
    quarter[q] = count_hues(slice, p.texts, test::kThreeWayHues)[Hue::Conflict];
  }
  for (int q = 0; q < 4; ++q) EXPECT_GT(quarter[q], 100u) << "quarter " << q;
}

// Faces within `radius` of vertex v's position removed (and the vertices only they used);
// positions and faces only.
Mesh delete_near(const Mesh& m, uint32_t v, double radius) {
  const Mesh nothing;
  geometry::MeshBuilder out(nothing);
  std::vector<uint32_t> id(m.vertex_count(), kNone), corners;
  for (uint32_t f = 0; f < m.face_count(); ++f) {
    if (geometry::distance(geometry::centroid(m, f), geometry::position(m, v)) < radius) continue;
    corners.clear();
    for (uint32_t k = m.face_offsets[f]; k < m.face_offsets[f + 1]; ++k) {
      uint32_t w = m.corner_vertices[k];
      if (id[w] == kNone) id[w] = out.add_vertex(geometry::position(m, w));
      corners.push_back(id[w]);
    }
    out.add_face(corners);
  }
  return out.finish();
}

// The close-up rows are below light gray rules across the whole width: the first, or -1.
int first_rule(const Image& img) {
  for (int y = 0; y < img.height; ++y) {
    bool all = true;
    for (int x = 0; x < img.width && all; ++x) all = img.at(x, y) == Rgba{200, 200, 200, 255};
    if (all) return y;
  }
  return -1;
}

TEST(ThreeWayPicture, SmallEditsOnABigMeshGetACloseUp) {
  // Positions and faces only, as the edit has them (changed uv would be an edit too).
  Mesh base = delete_near(test::load_mesh("meshes/c3d_beast.obj"), 0, 0.0);
  double lo[3], hi[3];
  for (int i = 0; i < 3; ++i) lo[i] = hi[i] = base.positions[i];
  for (size_t v = 0; v < base.vertex_count(); ++v)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], base.positions[3 * v + i]), hi[i] = std::max(hi[i], base.positions[3 * v + i]);
  double diag = std::hypot(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
  Mesh ours = delete_near(base, 1234, 0.015 * diag);
  ASSERT_LT(ours.face_count(), base.face_count());
  ASSERT_GT(ours.face_count(), base.face_count() - 500);  // a small edit: a few hundred faces of 32k
  merge::MergeResult r = merge::merge_meshes(base, ours, base);
  ASSERT_TRUE(r.clean());
  Picture p = draw(base, ours, base, r);
  int rule = first_rule(p.image);
  ASSERT_GT(rule, p.image.height / 3) << "no close-up row";
  size_t above = count_tints(p, 0, rule)[Hue::Ours], below = count_tints(p, rule)[Hue::Ours];
  EXPECT_GT(below, 1000u) << "the deletion is seen in the close-up";
  EXPECT_GT(below, 10 * above) << "and is much larger there than in the whole view";
  // A merge_case edit (a tenth of the diagonal) is big enough already: no close-up.
  CliHarness h;
  Triple t = merge_case(h, "c3d_spot.obj", "poke", "delete", 3);
  Image whole = render_three_way(t.base, t.ours, t.theirs, merge::merge_meshes(t.base, t.ours, t.theirs), RenderOptions{});
  EXPECT_EQ(first_rule(whole), -1);
}

TEST(ThreeWayPicture, EditsOnTheFarSideGetATurnedCloseUp) {
  // Seed 5 puts ours' deletion on spot's far side from the iso camera.
  CliHarness h;
  Triple t = merge_case(h, "c3d_spot.obj", "delete", "sculpt", 5);
  merge::MergeResult r = merge::merge_meshes(t.base, t.ours, t.theirs);
  ASSERT_TRUE(r.clean());
  Picture p = draw(t.base, t.ours, t.theirs, r);
  int rule = first_rule(p.image);
  ASSERT_GT(rule, p.image.height / 3) << "no close-up row";
  size_t above = count_tints(p, 0, rule)[Hue::Ours], below = count_tints(p, rule)[Hue::Ours];
  EXPECT_GT(below, 1000u);
  EXPECT_GT(below, 10 * above + 100);
}

TEST(ThreeWayPicture, LabelsOfOtherMeshesAreRefused) {
  Mesh base = test::load_mesh("meshes/c3d_spot.obj");
  Mesh other = test::load_mesh("meshes/c3d_suzanne.obj");
  merge::MergeResult r = merge::merge_meshes(base, base, base);
  EXPECT_THROW(render_three_way(base, other, base, r, RenderOptions{}), RenderError);
  merge::MergeResult empty;
  EXPECT_THROW(render_three_way(base, base, base, empty, RenderOptions{}), RenderError);
  RenderOptions huge;
  huge.width = 100000;
  EXPECT_THROW(render_three_way(base, base, base, r, huge), RenderError);
}

}  // namespace
}  // namespace mvcs::core::render
