// What the pictures show, read back from their pixels and their text boxes on real
// meshes: the palette's colours stay apart for colour-blind eyes, each kind of change is
// there exactly when the case has it (and the legend says so), every label fits the
// canvas without touching a mesh, and merge close-ups go to the conflict first.
#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/Box.h"
#include "core/geometry/Polygon.h"
#include "core/matching/MeshDiff.h"
#include "core/merge/MeshMerge.h"
#include "core/render/DiffPicture.h"
#include "core/render/ThreeWayPicture.h"
#include "tests/SharedData.h"
#include "tests/core/render/PaletteCounts.h"

namespace mvcs::core::render {
namespace {

using test::count_hues;
using test::Hue;
using test::texts_with;

// CIE L*a*b* of an sRGB colour as a dichromat sees it (Machado, Oliveira and Fernandes
// 2009, severity 1, in linear RGB).
std::array<double, 3> seen_lab(Rgba c, const double (&m)[3][3]) {
  auto linear = [](double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); };
  const double l[3] = {linear(c.r / 255.0), linear(c.g / 255.0), linear(c.b / 255.0)};
  double s[3];
  for (int i = 0; i < 3; ++i) s[i] = std::clamp(m[i][0] * l[0] + m[i][1] * l[1] + m[i][2] * l[2], 0.0, 1.0);
  const double x = (0.4124 * s[0] + 0.3576 * s[1] + 0.1805 * s[2]) / 0.9505, y = 0.2126 * s[0] + 0.7152 * s[1] + 0.0722 * s[2],
               z = (0.0193 * s[0] + 0.1192 * s[1] + 0.9505 * s[2]) / 1.089;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

TEST(PictureContent, TheKindsOfChangeStayApartForColourBlindEyes) {
  constexpr double kNormal[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  constexpr double kProtan[3][3] = {{0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}};
  constexpr double kDeutan[3][3] = {{0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}};
  constexpr double kTritan[3][3] = {{1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}};
  std::vector<Rgba> colors{kNeutralGray};
  for (const auto& [hue, c] : test::palette_hues()) colors.push_back(c);
  ASSERT_EQ(colors.size(), 8u);
  for (const auto* m : {&kNormal, &kProtan, &kDeutan, &kTritan})
    for (size_t i = 0; i < colors.size(); ++i)
      for (size_t j = i + 1; j < colors.size(); ++j) {
        auto a = seen_lab(colors[i], *m), b = seen_lab(colors[j], *m);
        double de = std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
        EXPECT_GT(de, 12.0) << "colours " << i << " and " << j << " under matrix " << (m - &kNormal);
      }
  // Blame's ramp: lightness rises with time, so order reads without hue.
  double last = -1;
  for (int k = 0; k <= 10; ++k) {
    double lightness = seen_lab(age_color(k / 10.0), kNormal)[0];
    EXPECT_GT(lightness, last + 3) << k;
    last = lightness;
  }
}

struct Picture {
  Image image;
  std::vector<TextBox> texts;
};

RenderOptions sized(int w, int h, std::vector<TextBox>& texts) {
  RenderOptions o;
  o.width = w, o.height = h;
  o.text_boxes = &texts;
  return o;
}

Picture two_way(const Mesh& a, const Mesh& b, int w = 1024, int h = 768, std::vector<std::string> title = {}) {
  Picture p;
  RenderOptions o = sized(w, h, p.texts);
  o.title = std::move(title);
  p.image = render_two_way(a, b, matching::diff_meshes(a, b), o, "base.obj", "ours.obj");
  return p;
}

TEST(PictureContent, ADiffShowsEachKindOfChangeItHasAndNoOther) {
  // Blender extruded faces near spot's lowest point: deleted, added and moved.
  Mesh base = test::load_mesh("merges/blender-spot/base.obj"), ours = test::load_mesh("merges/blender-spot/ours.obj");
  Picture p = two_way(base, ours);
  auto n = count_hues(p.image, p.texts, test::kTwoWayHues);
  EXPECT_GT(n[Hue::Deleted], 300u);
  EXPECT_GT(n[Hue::Added], 300u);
  EXPECT_GT(n[Hue::Moved], 300u);
  EXPECT_EQ(texts_with(p.texts, "deleted: 73 faces"), 1u);
  EXPECT_EQ(texts_with(p.texts, "added: 113 faces"), 1u);
  // Positions moved near spot's lowest x, nothing else: only the move's colour, and
  // only its line in the legend.
  Mesh moved = test::load_mesh("merges/blender-noise-spot/ours.obj");
  Picture q = two_way(test::load_mesh("merges/blender-noise-spot/base.obj"), moved);
  auto m = count_hues(q.image, q.texts, test::kTwoWayHues);
  EXPECT_GT(m[Hue::Moved], 1000u);
  EXPECT_EQ(m[Hue::Deleted], 0u);
  EXPECT_EQ(m[Hue::Added], 0u);
  EXPECT_EQ(m[Hue::Attributes], 0u);
  EXPECT_EQ(texts_with(q.texts, "deleted"), 0u);
  EXPECT_EQ(texts_with(q.texts, "added"), 0u);
  EXPECT_EQ(texts_with(q.texts, "moved: 147 vertices"), 1u);
}

// Every text inside the canvas, none overlapping another, and nothing but background
// and ink inside each: no label is cut off or drawn over a mesh.
void expect_labels_fit(const Picture& p) {
  ASSERT_FALSE(p.texts.empty());
  for (size_t i = 0; i < p.texts.size(); ++i) {
    const TextBox& t = p.texts[i];
    EXPECT_GE(t.x0, 0) << t.text;
    EXPECT_GE(t.y0, 0) << t.text;
    EXPECT_LE(t.x1, p.image.width) << t.text;
    EXPECT_LE(t.y1, p.image.height) << t.text;
    for (size_t j = i + 1; j < p.texts.size(); ++j) {
      const TextBox& u = p.texts[j];
      EXPECT_TRUE(t.x1 <= u.x0 || u.x1 <= t.x0 || t.y1 <= u.y0 || u.y1 <= t.y0) << t.text << " / " << u.text;
    }
    size_t foreign = 0;
    for (int y = std::max(0, t.y0); y < std::min(p.image.height, t.y1); ++y)
      for (int x = std::max(0, t.x0); x < std::min(p.image.width, t.x1); ++x) {
        Rgba c = p.image.at(x, y);
        foreign += !(c == kBackgroundWhite || c == kDarkInk);
      }
    EXPECT_EQ(foreign, 0u) << "'" << t.text << "' is drawn over something";
  }
}

// One small conflict on Blender-edited data: ours lifts the few vertices around spot's
// lowest point (a hoof); theirs is Blender's export (every normal rounded to 4 decimals,
// a move near the highest x) and also lowers them.
struct Conflicted {
  Mesh base, ours, theirs;
  merge::MergeResult result;
};
Conflicted conflict_in_blender_noise() {
  Conflicted c{test::load_mesh("merges/blender-noise-spot/base.obj"), {}, test::load_mesh("merges/blender-noise-spot/theirs.obj"), {}};
  c.ours = c.base;
  geometry::Box box;
  uint32_t lowest = 0;
  for (uint32_t v = 0; v < c.base.vertex_count(); ++v) {
    box.add(geometry::position(c.base, v));
    if (c.base.positions[3 * v + 1] < c.base.positions[3 * lowest + 1]) lowest = v;
  }
  const geometry::Vec3 at = geometry::position(c.base, lowest);
  const double r = 0.03 * box.diagonal(), lift = 0.01 * box.diagonal();
  for (Mesh* m : {&c.ours, &c.theirs})
    for (uint32_t v = 0; v < m->vertex_count(); ++v)
      if (geometry::distance(geometry::position(*m, v), at) < r) m->positions[3 * v + 1] += m == &c.ours ? lift : -lift;
  c.result = merge::merge_meshes(c.base, c.ours, c.theirs);
  return c;
}

TEST(PictureContent, LabelsFitTheCanvasAndNeverTouchAMesh) {
  Mesh base = test::load_mesh("merges/blender-spot/base.obj"), ours = test::load_mesh("merges/blender-spot/ours.obj");
  Conflicted c = conflict_in_blender_noise();
  const std::vector<std::string> title{"diff of models/characters/spot/spot_with_a_rather_long_name.obj, iso view",
                                       "from 1a2b3c4 'extrude the snout a little further than before' to work tree"};
  for (auto [w, h] : {std::pair{800, 600}, {1200, 900}, {1600, 900}, {1024, 768}}) {
    SCOPED_TRACE(std::to_string(w) + "x" + std::to_string(h));
    expect_labels_fit(two_way(base, ours, w, h, title));
    Picture p;
    RenderOptions o = sized(w, h, p.texts);
    o.title = title;
    p.image = render_three_way(c.base, c.ours, c.theirs, c.result, o);
    expect_labels_fit(p);
    EXPECT_GE(texts_with(p.texts, "conflict)"), 1u) << "the merged caption is whole (wrapped), not cut";
  }
}

TEST(PictureContent, UvChangesGetTheirLayoutBeforeAndAfter) {
  // minetest's chest: the lid's uvs move while its shape stays (and 8 vertices move by
  // a hair): the picture gets a row of the changed faces' uv layout.
  const std::string dir = "histories/minetest_game_chest_open/";
  Picture p = two_way(test::load_mesh(dir + "0001.obj"), test::load_mesh(dir + "0002.obj"), 1024, 768);
  ASSERT_EQ(texts_with(p.texts, "uv before"), 1u);
  ASSERT_EQ(texts_with(p.texts, "uv after"), 1u);
  int row = 0;
  for (const TextBox& t : p.texts)
    if (t.text.find("uv layout of the") == 0) row = t.y0;
  ASSERT_GT(row, p.image.height / 2);
  auto below = count_hues(p.image, p.texts, test::kTwoWayHues, row);
  EXPECT_GT(below[Hue::Attributes], 500u) << "the changed faces' outlines";
  EXPECT_EQ(below[Hue::Deleted] + below[Hue::Added] + below[Hue::Moved], 0u) << "nothing but uv there";
  expect_labels_fit(p);
  // No uv change, no uv row.
  Picture q = two_way(test::load_mesh("merges/blender-noise-spot/base.obj"), test::load_mesh("merges/blender-noise-spot/ours.obj"));
  EXPECT_EQ(texts_with(q.texts, "uv before"), 0u);
}

// Pixels of the markers' black outside the labels (and the legend's swatch).
size_t marker_pixels(const Picture& p) {
  std::vector<uint8_t> text(size_t(p.image.width) * size_t(p.image.height), 0);
  for (const TextBox& t : p.texts)
    for (int y = std::max(0, t.y0 - 8); y < std::min(p.image.height, t.y1 + 8); ++y)
      for (int x = std::max(0, t.x0 - 28); x < std::min(p.image.width, t.x1 + 4); ++x) text[size_t(y) * size_t(p.image.width) + size_t(x)] = 1;
  size_t n = 0;
  for (int y = 0; y < p.image.height; ++y)
    for (int x = 0; x < p.image.width; ++x) n += !text[size_t(y) * size_t(p.image.width) + size_t(x)] && p.image.at(x, y) == kMarkBlack;
  return n;
}

TEST(PictureContent, MergedVerticesAreMarked) {
  // minetest's chest, third version: the lid's hinge edge loses two vertices, welded
  // onto the ones beside them.
  const std::string dir = "histories/minetest_game_chest_open/";
  Mesh before = test::load_mesh(dir + "0002.obj"), after = test::load_mesh(dir + "0003.obj");
  matching::MeshDiff d = matching::diff_meshes(before, after);
  ASSERT_EQ(d.vertices_deleted.size(), 2u);
  Picture p = two_way(before, after);
  EXPECT_EQ(texts_with(p.texts, "merged or split: 2 vertices"), 1u);
  EXPECT_GT(marker_pixels(p), 40u) << "the crosses";
  // A move alone merges nothing: no crosses, no legend line.
  Picture q = two_way(test::load_mesh("merges/blender-noise-spot/base.obj"), test::load_mesh("merges/blender-noise-spot/ours.obj"));
  EXPECT_EQ(texts_with(q.texts, "merged or split"), 0u);
  EXPECT_EQ(marker_pixels(q), 0u);
}

TEST(PictureContent, NormalChangesAreDrawnAsHedgehogs) {
  // Suzanne with the normals of one side of her head turned a quarter: the shape stays,
  // so only hedgehog lines (before and after) and the legend show it.
  const Mesh before = test::load_mesh("meshes/c3d_suzanne.obj");
  ASSERT_FALSE(before.normals.empty());
  Mesh after = before;
  for (size_t n = 0; n < after.normals.size() / 3; ++n)
    if (after.normals[3 * n] > 0.5) std::swap(after.normals[3 * n + 1], after.normals[3 * n + 2]);
  const matching::MeshDiff d = matching::diff_meshes(before, after);
  ASSERT_GT(d.faces_attributes_changed.size(), 10u);
  ASSERT_TRUE(d.vertices_moved.empty());
  Picture p = two_way(before, after);
  EXPECT_EQ(texts_with(p.texts, "normals changed: "), 1u);
  EXPECT_GT(marker_pixels(p), 200u) << "the hedgehog lines";
  expect_labels_fit(p);
  // A uv change keeps its normals: no lines, no legend line.
  const std::string dir = "histories/minetest_game_chest_open/";
  Picture q = two_way(test::load_mesh(dir + "0001.obj"), test::load_mesh(dir + "0002.obj"));
  EXPECT_EQ(texts_with(q.texts, "normals changed"), 0u);
}

TEST(PictureContent, MergeCloseUpsShowTheConflictNotTheNoise) {
  Conflicted c = conflict_in_blender_noise();
  ASSERT_EQ(c.result.conflicts.size(), 1u);
  Picture p;
  RenderOptions o = sized(1024, 768, p.texts);
  p.image = render_three_way(c.base, c.ours, c.theirs, c.result, o);
  ASSERT_EQ(texts_with(p.texts, "close-up 1"), 1u) << "a small conflict gets a close-up";
  int row = 0;
  for (const TextBox& t : p.texts)
    if (t.text.find("close-up 1") == 0) row = t.y0;
  auto below = count_hues(p.image, p.texts, test::kThreeWayHues, row);
  EXPECT_GT(below[Hue::Conflict], 1000u) << "the close-up shows the conflict's yellow";
}

TEST(PictureContent, AConflictOverMostOfTheMeshIsAnOutline) {
  // Both sides move every vertex above the legs, differently: one conflict over most of
  // spot, its boundary a ring around the legs.
  Mesh base = test::load_mesh("merges/blender-noise-spot/base.obj"), ours = base, theirs = base;
  geometry::Box box;
  for (uint32_t v = 0; v < base.vertex_count(); ++v) box.add(geometry::position(base, v));
  const double legs = box.lo[1] + 0.3 * (box.hi[1] - box.lo[1]), d = 0.01 * box.diagonal();
  for (uint32_t v = 0; v < base.vertex_count(); ++v) {
    const double y = base.positions[3 * v + 1];
    if (y <= legs) continue;
    ours.positions[3 * v + 1] += d * (y - legs);
    theirs.positions[3 * v + 2] += d * (y - legs);
  }
  merge::MergeResult r = merge::merge_meshes(base, ours, theirs);
  ASSERT_EQ(r.conflicts.size(), 1u);
  ASSERT_GT(r.conflicts[0].base_faces, base.face_count() / 2);
  Picture p;
  RenderOptions o = sized(1024, 768, p.texts);
  p.image = render_three_way(base, ours, theirs, r, o);
  auto n = count_hues(p.image, p.texts, test::kThreeWayHues);
  EXPECT_GT(n[Hue::Ours], 5000u) << "each side's colours show through";
  EXPECT_GT(n[Hue::Theirs], 5000u);
  EXPECT_GT(n[Hue::Conflict], 300u) << "the outline";
  EXPECT_LT(n[Hue::Conflict], n[Hue::Ours] / 4) << "an outline, not a fill";
  EXPECT_EQ(texts_with(p.texts, "(outlined)"), 1u);
}

}  // namespace
}  // namespace mvcs::core::render
