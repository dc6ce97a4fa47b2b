// The three-way picture on merge_case.py triples of a shared mesh: ours' edits in light
// tints, theirs' in dark tints, yellow exactly when there are conflicts, close-ups for
// small edits on a big mesh, and bad labels refused.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "core/MeshFile.h"
#include "core/geometry/MeshBuilder.h"
#include "core/geometry/Polygon.h"
#include "core/merge/MeshMerge.h"
#include "core/render/ThreeWayPicture.h"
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

// Colour families, by channel ratios (lighting scales all three channels alike).
enum class Tint { LightGreen, DarkGreen, LightRed, DarkRed, Yellow, Blue, Other };
Tint tint_of(Rgba c) {
  double r = c.r, g = c.g, b = c.b;
  if (r + g + b < 60) return Tint::Other;  // edges and text
  if (g > r && g > b) {
    if (r / g > 0.45 && r / g < 0.85 && b / g > 0.4 && b / g < 0.8) return Tint::LightGreen;
    if (r / g < 0.3 && b / g < 0.55) return Tint::DarkGreen;
  }
  if (r > g && r > b) {
    if (g / r > 0.75 && g / r < 1.0 && b / r < 0.3) return Tint::Yellow;
    if (g / r > 0.45 && g / r < 0.7 && b / r > 0.4 && b / r < 0.7) return Tint::LightRed;
    if (g / r < 0.25 && b / r < 0.3) return Tint::DarkRed;
  }
  if (b > r + 30 && b > g + 15) return Tint::Blue;
  return Tint::Other;
}

// The legend box: framed in ink from its top-left corner near (10, 10).
struct Box {
  int x1 = 0, y1 = 0;
};
Box legend_box(const Image& img) {
  auto dark = [&](int x, int y) {
    Rgba c = img.at(x, y);
    return c.r < 60 && c.g < 60 && c.b < 60;
  };
  for (int d = 0; d < 40; ++d)
    if (dark(d, d)) {
      Box b{d, d};
      while (b.x1 + 1 < img.width && dark(b.x1 + 1, d)) ++b.x1;
      while (b.y1 + 1 < img.height && dark(d, b.y1 + 1)) ++b.y1;
      return b;
    }
  return {};
}

// Pixels of each tint outside the legend, in rows [y0, y1).
std::map<Tint, size_t> count_tints(const Image& img, int y0 = 0, int y1 = -1) {
  Box legend = legend_box(img);
  if (y1 < 0) y1 = img.height;
  std::map<Tint, size_t> n;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < img.width; ++x)
      if (x > legend.x1 || y > legend.y1) ++n[tint_of(img.at(x, y))];
  return n;
}

TEST(ThreeWayPicture, ApartEditsInLightAndDarkTintsAndNoYellow) {
  CliHarness h;
  Triple t = merge_case(h, "c3d_spot.obj", "poke", "delete", 3);
  merge::MergeResult r = merge::merge_meshes(t.base, t.ours, t.theirs);
  ASSERT_TRUE(r.clean());
  Image img = render_three_way(t.base, t.ours, t.theirs, r, RenderOptions{});
  EXPECT_EQ(img.width, 1024);
  EXPECT_EQ(img.height, 768);
  auto n = count_tints(img);
  EXPECT_GT(n[Tint::LightGreen], 300u) << "ours' added faces, on ours and merged";
  EXPECT_GT(n[Tint::LightRed], 300u) << "ours' replaced faces, on base";
  EXPECT_GT(n[Tint::DarkRed], 300u) << "theirs' deleted faces, on base";
  EXPECT_EQ(n[Tint::Yellow], 0u) << "no conflicts, no yellow";
  // Theirs sculpts: dark blue, and the colours of poke stay light.
  Triple s = merge_case(h, "c3d_spot.obj", "poke", "sculpt", 4);
  merge::MergeResult rs = merge::merge_meshes(s.base, s.ours, s.theirs);
  ASSERT_TRUE(rs.clean());
  auto ns = count_tints(render_three_way(s.base, s.ours, s.theirs, rs, RenderOptions{}));
  EXPECT_GT(ns[Tint::Blue], 300u);
  EXPECT_GT(ns[Tint::LightGreen], 300u);
  EXPECT_EQ(ns[Tint::Yellow], 0u);
}

TEST(ThreeWayPicture, ConflictsAreYellowOnAllPanels) {
  CliHarness h;
  Triple t = merge_case(h, "c3d_spot.obj", "delete", "poke", 3, "--overlap");
  merge::MergeResult r = merge::merge_meshes(t.base, t.ours, t.theirs);
  ASSERT_FALSE(r.clean());
  Image img = render_three_way(t.base, t.ours, t.theirs, r, RenderOptions{});
  // Four panels left to right: yellow in each quarter of the width.
  Box legend = legend_box(img);
  size_t quarter[4] = {0, 0, 0, 0};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if ((x > legend.x1 || y > legend.y1) && tint_of(img.at(x, y)) == Tint::Yellow) ++quarter[x * 4 / img.width];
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
  Image img = render_three_way(base, ours, base, r, RenderOptions{});
  int rule = first_rule(img);
  ASSERT_GT(rule, img.height / 3) << "no close-up row";
  size_t above = count_tints(img, 0, rule)[Tint::LightRed], below = count_tints(img, rule)[Tint::LightRed];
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
  Image img = render_three_way(t.base, t.ours, t.theirs, r, RenderOptions{});
  int rule = first_rule(img);
  ASSERT_GT(rule, img.height / 3) << "no close-up row";
  size_t above = count_tints(img, 0, rule)[Tint::LightRed], below = count_tints(img, rule)[Tint::LightRed];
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
