// The offscreen renderer on real meshes: colours where the contract puts them, panels
// side by side, views along their axes, legends and captions, bad input, PNG files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <limits>
#include <thread>

#include "core/render/Renderer.h"
#include "tests/SharedData.h"

namespace mvcs::core::render {
namespace {

namespace fs = std::filesystem;

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary);
  out << bytes;
}

constexpr Rgba kWhite{255, 255, 255, 255};
constexpr Rgba kRed{230, 30, 30, 255}, kGreen{30, 200, 30, 255}, kBlue{30, 30, 230, 255};

Mesh make_mesh(const std::vector<double>& positions, const std::vector<std::vector<uint32_t>>& faces) {
  Mesh m;
  m.positions = positions;
  for (const auto& f : faces) {
    m.corner_vertices.insert(m.corner_vertices.end(), f.begin(), f.end());
    m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
  }
  return m;
}

// Appends an axis-aligned box of half-size h centred at (x, y, z) as 6 quads.
void add_box(Mesh& m, double x, double y, double z, double h) {
  uint32_t base = uint32_t(m.vertex_count());
  for (int i = 0; i < 8; ++i) {
    m.positions.push_back(x + (i & 1 ? h : -h));
    m.positions.push_back(y + (i & 2 ? h : -h));
    m.positions.push_back(z + (i & 4 ? h : -h));
  }
  const uint32_t quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    for (uint32_t c : q) m.corner_vertices.push_back(base + c);
    m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
  }
}

RenderOptions small_options(View view = View::front) {
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.view = view;
  return o;
}

struct Box {
  int x0 = INT32_MAX, y0 = INT32_MAX, x1 = -1, y1 = -1;  // inclusive
  bool empty() const { return x1 < 0; }
  int cx() const { return (x0 + x1) / 2; }
  int cy() const { return (y0 + y1) / 2; }
};

// The bounding box of the pixels for which `pred` holds.
template <class P>
Box box_of(const Image& img, P pred) {
  Box b;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (pred(img.at(x, y))) {
        b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
      }
  return b;
}

Box content_box(const Image& img) {
  return box_of(img, [](Rgba c) { return c != kWhite; });
}

bool reddish(Rgba c) { return c.r > 120 && c.r > c.g + 80 && c.r > c.b + 80; }
bool greenish(Rgba c) { return c.g > 100 && c.g > c.r + 60 && c.g > c.b + 60; }
bool bluish(Rgba c) { return c.b > 120 && c.b > c.r + 80 && c.b > c.g + 80; }

template <class P>
size_t count_in(const Image& img, int x0, int y0, int x1, int y1, P pred) {
  size_t n = 0;
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) n += pred(img.at(x, y));
  return n;
}

TEST(Renderer, ParseView) {
  EXPECT_EQ(parse_view("front"), View::front);
  EXPECT_EQ(parse_view("side"), View::side);
  EXPECT_EQ(parse_view("top"), View::top);
  EXPECT_EQ(parse_view("iso"), View::iso);
  EXPECT_EQ(parse_view("Front"), std::nullopt);
  EXPECT_EQ(parse_view(""), std::nullopt);
}

TEST(Renderer, FaceColouredCubeIsRedInTheMiddleAndBackgroundInTheCorners) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  Panel p{&cube, std::vector<Rgba>(cube.face_count(), kRed), {}, ""};
  for (View v : {View::front, View::side, View::top, View::iso}) {
    SCOPED_TRACE(int(v));
    RenderOptions o = small_options(v);
    o.edges = false;  // the side and top views have an edge through the middle
    Image img = render({p}, {}, o);
    ASSERT_EQ(img.width, 320);
    ASSERT_EQ(img.height, 240);
    ASSERT_EQ(img.rgba.size(), size_t(320 * 240 * 4));
    EXPECT_TRUE(reddish(img.at(160, 120))) << int(img.at(160, 120).r) << "," << int(img.at(160, 120).g);
    for (auto [x, y] : {std::pair{0, 0}, {319, 0}, {0, 239}, {319, 239}}) EXPECT_EQ(img.at(x, y), kWhite);
    // Framing: the cube fills the frame along one axis, inside the margin.
    Box b = content_box(img);
    ASSERT_FALSE(b.empty());
    EXPECT_GE(b.x0, 5);
    EXPECT_GE(b.y0, 5);
    EXPECT_LE(b.x1, 314);
    EXPECT_LE(b.y1, 234);
    EXPECT_TRUE(b.y1 - b.y0 > 180 || b.x1 - b.x0 > 260) << b.x0 << " " << b.y0 << " " << b.x1 << " " << b.y1;
  }
}

TEST(Renderer, UncolouredFacesAreNeutralGrayAndShaded) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  Image img = render({Panel{&cube, {}, {}, ""}}, {}, small_options(View::iso));
  Rgba c = img.at(160, 120);
  EXPECT_EQ(c.r, c.g);
  EXPECT_EQ(c.g, c.b);
  EXPECT_LT(c.r, 255);
  EXPECT_GT(c.r, 40);
  // The iso view sees three faces of the cube at three different brightnesses.
  std::set<int> levels;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      if (Rgba p = img.at(x, y); p != kWhite && p.r == p.g && p.g == p.b && p.r > 60) levels.insert(p.r);
  EXPECT_GE(levels.size(), 3u);
}

TEST(Renderer, TwoPanelsSitSideBySide) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  Panel left{&cube, std::vector<Rgba>(cube.face_count(), kRed), {}, "left"};
  Panel right{&cube, std::vector<Rgba>(cube.face_count(), kBlue), {}, "right"};
  for (View v : {View::front, View::side, View::top, View::iso}) {
    SCOPED_TRACE(int(v));
    Image img = render({left, right}, {}, small_options(v));
    EXPECT_GT(count_in(img, 0, 0, 160, 240, reddish), 500u);
    EXPECT_EQ(count_in(img, 0, 0, 160, 240, bluish), 0u);
    EXPECT_GT(count_in(img, 160, 0, 320, 240, bluish), 500u);
    EXPECT_EQ(count_in(img, 160, 0, 320, 240, reddish), 0u);
    // The gap between them is background from top to bottom above the captions.
    EXPECT_EQ(count_in(img, 158, 0, 162, 200, [](Rgba c) { return c != kWhite; }), 0u);
    // Same mesh, same scale: the two panels are equally large.
    Box a = box_of(img, reddish), b = box_of(img, bluish);
    EXPECT_NEAR(a.x1 - a.x0, b.x1 - b.x0, 2);
    EXPECT_NEAR(a.y1 - a.y0, b.y1 - b.y0, 2);
    EXPECT_NEAR(a.cy(), b.cy(), 2);
  }
}

TEST(Renderer, PanelsShareOneScale) {
  Mesh big, little;
  add_box(big, 0, 0, 0, 1.0);
  add_box(little, 5, 5, 5, 0.5);  // where a mesh sits does not matter, only its size
  Image img = render({Panel{&big, std::vector<Rgba>(6, kRed), {}, ""}, Panel{&little, std::vector<Rgba>(6, kBlue), {}, ""}},
                     {}, small_options());
  Box left = box_of(img, reddish), right = box_of(img, bluish);
  ASSERT_FALSE(left.empty());
  ASSERT_FALSE(right.empty());
  EXPECT_LT(left.x1, right.x0);
  EXPECT_NEAR(double(right.x1 - right.x0) / (left.x1 - left.x0), 0.5, 0.03);
  EXPECT_NEAR(double(right.y1 - right.y0) / (left.y1 - left.y0), 0.5, 0.03);
  EXPECT_NEAR(left.cy(), right.cy(), 1);  // box centres on one line
}

TEST(Renderer, ViewsLookAlongTheirAxes) {
  // A gray centre box with coloured markers at +X (red), +Y (green) and -Z (blue).
  Mesh m;
  add_box(m, 0, 0, 0, 1);
  add_box(m, 3, 0, 0, 0.5);
  add_box(m, 0, 3, 0, 0.5);
  add_box(m, 0, 0, -3, 0.5);
  std::vector<Rgba> colours(24, kNeutralGray);
  for (int f = 6; f < 12; ++f) colours[size_t(f)] = kRed;
  for (int f = 12; f < 18; ++f) colours[size_t(f)] = kGreen;
  for (int f = 18; f < 24; ++f) colours[size_t(f)] = kBlue;
  Panel p{&m, colours, {}, ""};
  RenderOptions base = small_options();
  base.edges = false;  // edge pixels over white would count as gray
  auto options = [&](View v) {
    RenderOptions o = base;
    o.view = v;
    return o;
  };
  auto centre_of = [](const Image& img, bool (*pred)(Rgba)) { return box_of(img, pred); };
  {
    Image img = render({p}, {}, options(View::front));  // right = +X, up = +Y
    Box r = centre_of(img, reddish), g = centre_of(img, greenish), gray = box_of(img, [](Rgba c) {
      return c != kWhite && c.r == c.g && c.g == c.b;
    });
    ASSERT_FALSE(r.empty());
    ASSERT_FALSE(g.empty());
    EXPECT_GT(r.cx(), gray.cx() + 20);
    EXPECT_LT(g.cy(), gray.cy() - 20);  // image rows go down
  }
  {
    Image img = render({p}, {}, options(View::side));  // right = -Z, up = +Y
    Box b = centre_of(img, bluish), g = centre_of(img, greenish), r = centre_of(img, reddish);
    ASSERT_FALSE(b.empty());
    EXPECT_GT(b.cx(), g.cx() + 20);
    EXPECT_LT(g.cy(), b.cy() - 20);
    EXPECT_FALSE(r.empty());  // the red marker faces the camera
  }
  {
    Image img = render({p}, {}, options(View::top));  // right = +X, up = -Z
    Box b = centre_of(img, bluish), r = centre_of(img, reddish);
    ASSERT_FALSE(b.empty());
    ASSERT_FALSE(r.empty());
    EXPECT_GT(r.cx(), b.cx() + 20);
    EXPECT_LT(b.cy(), r.cy() - 20);
  }
  {
    Image img = render({p}, {}, options(View::iso));  // from (+1,+1,+1): +X right-ish, +Y up
    Box r = centre_of(img, reddish), g = centre_of(img, greenish), b = centre_of(img, bluish);
    ASSERT_FALSE(r.empty());
    ASSERT_FALSE(g.empty());
    ASSERT_FALSE(b.empty());
    Box gray = box_of(img, [](Rgba c) { return c != kWhite && c.r == c.g && c.g == c.b; });
    // +X and -Z both project to the right of the centre, +X lower, -Z higher; +Y above.
    EXPECT_GT(r.cx(), gray.cx() + 20);
    EXPECT_GT(b.cx(), gray.cx() + 20);
    EXPECT_NEAR(r.cx(), b.cx(), 3);
    EXPECT_LT(b.cy(), r.cy() - 20);
    EXPECT_LT(g.cy(), gray.cy() - 20);
    EXPECT_NEAR(g.cx(), gray.cx(), 3);
  }
}

TEST(Renderer, VertexColoursAreInterpolatedWhenTheFaceColourIsTransparent) {
  // One quad in the XY plane: red, green, blue and white corners.
  Mesh quad = make_mesh({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, {{0, 1, 2, 3}});
  std::vector<Rgba> corners{{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  RenderOptions o = small_options();
  o.edges = false;
  Image a = render({Panel{&quad, {kUseVertexColors}, corners, ""}}, {}, o);
  Image b = render({Panel{&quad, {}, corners, ""}}, {}, o);
  EXPECT_EQ(a.rgba, b.rgba);
  Box q = content_box(a);
  ASSERT_FALSE(q.empty());
  int dx = (q.x1 - q.x0) / 10, dy = (q.y1 - q.y0) / 10;
  EXPECT_TRUE(reddish(a.at(q.x0 + dx, q.y1 - dy)));    // (0,0): bottom left
  EXPECT_TRUE(greenish(a.at(q.x1 - dx, q.y1 - dy)));   // (1,0): bottom right
  EXPECT_TRUE(bluish(a.at(q.x1 - dx, q.y0 + dy)));     // (1,1): top right
  Rgba tl = a.at(q.x0 + dx, q.y0 + dy);                // (0,1): white, lit
  EXPECT_GT(int(tl.g), 150);
  EXPECT_GT(int(tl.r), 150);
  // Between the red and the green corner the colour is a blend of both.
  Rgba mid = a.at(q.cx(), q.y1 - dy / 2);
  EXPECT_GT(int(mid.r), 60);
  EXPECT_GT(int(mid.g), 60);
  // A face colour with alpha wins over the vertex colours.
  Image c = render({Panel{&quad, {kRed}, corners, ""}}, {}, o);
  EXPECT_TRUE(reddish(c.at(q.x1 - dx, q.y1 - dy)));
  EXPECT_TRUE(reddish(c.at(q.x0 + dx, q.y0 + dy)));
}

TEST(Renderer, EdgesAreDrawnDarkerOnTop) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  RenderOptions on = small_options(View::iso), off = on;
  off.edges = false;
  std::vector<Rgba> white(cube.face_count(), Rgba{250, 250, 250, 255});
  Image a = render({Panel{&cube, white, {}, ""}}, {}, on), b = render({Panel{&cube, white, {}, ""}}, {}, off);
  size_t darker = 0, lighter = 0;
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x) {
      darker += a.at(x, y).r + 50 < b.at(x, y).r;
      lighter += a.at(x, y).r > b.at(x, y).r;
    }
  EXPECT_GT(darker, 300u);  // 9 visible cube edges, about a pixel wide
  EXPECT_EQ(lighter, 0u);
  EXPECT_EQ(content_box(a).x0, content_box(b).x0);
}

TEST(Renderer, BackFacesAreLitLikeFrontFaces) {
  Mesh ccw = make_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {{0, 1, 2}});
  Mesh cw = make_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {{0, 2, 1}});
  for (View v : {View::front, View::iso}) {
    Image a = render({Panel{&ccw, {}, {}, ""}}, {}, small_options(v));
    Image b = render({Panel{&cw, {}, {}, ""}}, {}, small_options(v));
    EXPECT_EQ(a.rgba, b.rgba);
    EXPECT_FALSE(content_box(a).empty());
  }
}

TEST(Renderer, LegendIsDrawnTopLeft) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  std::vector<LegendEntry> legend{{Rgba{0, 0, 255, 255}, "deleted"}, {Rgba{0, 255, 0, 255}, "added faces"}};
  RenderOptions o = small_options(View::iso);
  Image with = render({Panel{&cube, {}, {}, ""}}, legend, o);
  Image without = render({Panel{&cube, {}, {}, ""}}, {}, o);
  auto pure_blue = [](Rgba c) { return c == Rgba{0, 0, 255, 255}; };
  auto pure_green = [](Rgba c) { return c == Rgba{0, 255, 0, 255}; };
  auto ink = [](Rgba c) { return c.r < 60 && c.g < 60 && c.b < 60; };
  Box blue = box_of(with, pure_blue), green = box_of(with, pure_green);
  ASSERT_FALSE(blue.empty());
  ASSERT_FALSE(green.empty());
  EXPECT_LT(blue.x1, 40);
  EXPECT_LT(blue.y1, 40);
  // Entries in reading order: below, or right of it on the same row.
  EXPECT_TRUE(green.y0 > blue.y1 || (green.x0 > blue.x1 && green.y0 == blue.y0));
  EXPECT_GE(blue.x1 - blue.x0, 8);  // a swatch, not a stray pixel
  // Labels right of the swatches, in dark ink.
  EXPECT_GT(count_in(with, blue.x1 + 2, blue.y0, 200, blue.y1 + 1, ink), 20u);
  EXPECT_EQ(count_in(without, 0, 0, 320, 240, pure_blue), 0u);
  EXPECT_EQ(count_in(without, 0, 0, 120, 40, ink), 0u);
  // The mesh is moved clear of the legend box.
  Box gray = box_of(with, [](Rgba c) { return c != kWhite && c.r == c.g && c.g == c.b && c.r > 60; });
  EXPECT_TRUE(gray.x0 > green.x1 + 2 || gray.y0 > green.y1 + 2);
}

TEST(Renderer, CaptionsAreDrawnUnderTheirPanels) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  RenderOptions o = small_options(View::front);
  o.edges = false;
  std::vector<Rgba> white(cube.face_count(), Rgba{250, 250, 250, 255});
  Image img = render({Panel{&cube, white, {}, "AAA"}, Panel{&cube, white, {}, "BBB"}}, {}, o);
  // Blank captions keep the same layout and draw nothing.
  Image bare = render({Panel{&cube, white, {}, " "}, Panel{&cube, white, {}, " "}}, {}, o);
  auto ink = [](Rgba c) { return c.r < 60 && c.g < 60 && c.b < 60; };
  EXPECT_EQ(count_in(bare, 0, 0, 320, 240, ink), 0u);
  Box left = box_of(img, [&](Rgba c) { return ink(c); });
  ASSERT_FALSE(left.empty());
  Box mesh = box_of(bare, [](Rgba c) { return c != kWhite; });
  EXPECT_GT(left.y0, mesh.y1);  // below the panels
  EXPECT_LT(left.y1, 240);
  EXPECT_GT(count_in(img, 0, mesh.y1, 160, 240, ink), 20u);
  EXPECT_GT(count_in(img, 160, mesh.y1, 320, 240, ink), 20u);
  EXPECT_EQ(count_in(img, 0, 0, 320, mesh.y1, ink), 0u);
}

TEST(Renderer, NonFiniteAndShortFacesAreSkippedAndNotFramed) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  Mesh odd = cube;
  double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  uint32_t n = uint32_t(odd.vertex_count());
  odd.positions.insert(odd.positions.end(), {nan, 0, 0, 1e3, inf, 0, 50, 50, 50});
  for (std::vector<uint32_t> f : {std::vector<uint32_t>{0, 1, n}, {n + 1, 2, 3, 4}, {n + 2}, {n + 2, 0}, {}}) {
    odd.corner_vertices.insert(odd.corner_vertices.end(), f.begin(), f.end());
    odd.face_offsets.push_back(uint32_t(odd.corner_vertices.size()));
  }
  odd.polylines.push_back(Polyline{{n + 2, 0}, {}, kNone, kNone, kNone});
  RenderOptions o = small_options(View::iso);
  Image expected = render({Panel{&cube, {}, {}, "cube"}}, {}, o);
  Image got = render({Panel{&odd, {}, {}, "cube"}}, {}, o);
  EXPECT_EQ(got.rgba, expected.rgba);
  // With colours for every face, skipped ones included.
  std::vector<Rgba> colours(odd.face_count(), kRed);
  Image red = render({Panel{&odd, colours, {}, ""}}, {}, o);
  EXPECT_TRUE(reddish(red.at(160, 120)));
}

TEST(Renderer, DegenerateFacesDoNotBreakTheRender) {
  // Repeated corners, zero area, collinear points and a bow tie, beside a real triangle.
  Mesh m = make_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0, 2, 0, 0, 1, 1, 0},
                     {{0, 0, 1}, {2, 2, 2}, {0, 1, 3}, {0, 3, 1, 3}, {0, 4, 1, 2}, {0, 1, 2}, {1, 1, 1, 1, 1}});
  for (View v : {View::front, View::side, View::top, View::iso}) {
    Image img = render({Panel{&m, {}, {}, "degenerate"}}, {}, small_options(v));
    EXPECT_EQ(img.at(0, 0), kWhite);
  }
  Image front = render({Panel{&m, {}, {}, ""}}, {}, small_options(View::front));
  EXPECT_FALSE(content_box(front).empty());
  // Coordinates far beyond what a float can place are skipped like NaN.
  Mesh huge = make_mesh({-1e308, 0, 0, 1e308, 0, 0, 0, 1e308, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0},
                        {{0, 1, 2}, {3, 4, 5}});
  Mesh plain = make_mesh({0, 0, 0, 1, 0, 0, 0, 1, 0}, {{0, 1, 2}});
  for (View v : {View::front, View::iso})
    EXPECT_EQ(render({Panel{&huge, {}, {}, ""}}, {}, small_options(v)).rgba,
              render({Panel{&plain, {}, {}, ""}}, {}, small_options(v)).rgba);
}

TEST(Renderer, EmptyMeshesKeepTheirSlot) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  Mesh empty;
  Mesh nan_only = make_mesh({NAN, NAN, NAN, 0, 0, 0, 1, 0, 0}, {{0, 1, 2}});
  Mesh lines_only = make_mesh({0, 0, 0, 1, 0, 0}, {});
  lines_only.polylines.push_back(Polyline{{0, 1}, {}, kNone, kNone, kNone});
  RenderOptions o = small_options();
  for (const Mesh* m : std::initializer_list<const Mesh*>{&empty, &nan_only, &lines_only, nullptr}) {
    Image alone = render({Panel{m, {}, {}, ""}}, {}, o);
    EXPECT_EQ(count_in(alone, 0, 0, 320, 240, [](Rgba c) { return c != kWhite; }), 0u);
    std::vector<Rgba> red(cube.face_count(), kRed);
    Image left = render({Panel{&cube, red, {}, ""}, Panel{m, {}, {}, ""}}, {}, o);
    Image right = render({Panel{m, {}, {}, ""}, Panel{&cube, red, {}, ""}}, {}, o);
    EXPECT_GT(count_in(left, 0, 0, 160, 240, reddish), 500u);
    EXPECT_EQ(count_in(left, 160, 0, 320, 240, [](Rgba c) { return c != kWhite; }), 0u);
    EXPECT_GT(count_in(right, 160, 0, 320, 240, reddish), 500u);
    EXPECT_EQ(count_in(right, 0, 0, 160, 240, [](Rgba c) { return c != kWhite; }), 0u);
  }
  EXPECT_EQ(render({}, {}, o).rgba, render({Panel{&empty, {}, {}, ""}}, {}, o).rgba);
}

TEST(Renderer, BadInputThrowsRenderError) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  RenderOptions o = small_options();
  EXPECT_THROW(render({Panel{&cube, std::vector<Rgba>(3, kRed), {}, ""}}, {}, o), RenderError);
  EXPECT_THROW(render({Panel{&cube, {}, std::vector<Rgba>(cube.vertex_count() + 1, kRed), ""}}, {}, o), RenderError);
  for (auto [w, h] : {std::pair{0, 10}, {10, 0}, {-5, 10}, {9000, 10}}) {
    RenderOptions bad = o;
    bad.width = w;
    bad.height = h;
    EXPECT_THROW(render({Panel{&cube, {}, {}, ""}}, {}, bad), RenderError);
  }
  RenderOptions tiny = o;
  tiny.width = tiny.height = 1;
  EXPECT_EQ(render({Panel{&cube, {}, {}, "x"}}, {{kRed, "legend"}}, tiny).rgba.size(), 4u);
}

TEST(Renderer, SupersamplingSmoothsButKeepsTheLayout) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  RenderOptions o = small_options(View::iso);
  RenderOptions o1 = o;
  o1.supersample = 1;
  Image a = render({Panel{&cube, {}, {}, ""}}, {}, o), b = render({Panel{&cube, {}, {}, ""}}, {}, o1);
  Box ba = content_box(a), bb = content_box(b);
  EXPECT_NEAR(ba.x0, bb.x0, 2);
  EXPECT_NEAR(ba.x1, bb.x1, 2);
  EXPECT_NEAR(ba.y0, bb.y0, 2);
  EXPECT_NEAR(ba.y1, bb.y1, 2);
  EXPECT_NE(a.rgba, b.rgba);
}

TEST(Renderer, LargeSharedMeshRendersFramed) {
  Mesh beast = test::load_mesh("meshes/c3d_beast.obj");
  RenderOptions o;
  o.view = View::front;
  Image img = render({Panel{&beast, {}, {}, "beast"}}, {}, o);
  Box b = content_box(img);
  ASSERT_FALSE(b.empty());
  EXPECT_GT(b.x1 - b.x0, 600);  // the beast stands with its arms wide
  EXPECT_GE(b.x0, 20);
  EXPECT_LE(b.x1, 1004);
  EXPECT_GE(b.y0, 20);
}

TEST(Renderer, ConcurrentRendersAgreeWithSerialOnes) {
  Mesh beast = test::load_mesh("meshes/c3d_beast.obj");
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  RenderOptions o = small_options(View::iso);
  Image serial_a = render({Panel{&beast, {}, {}, "a"}}, {}, o);
  Image serial_b = render({Panel{&cube, {}, {}, "b"}}, {}, o);
  Image a, b;
  std::thread ta([&] { a = render({Panel{&beast, {}, {}, "a"}}, {}, o); });
  std::thread tb([&] { b = render({Panel{&cube, {}, {}, "b"}}, {}, o); });
  ta.join();
  tb.join();
  EXPECT_EQ(a.rgba, serial_a.rgba);
  EXPECT_EQ(b.rgba, serial_b.rgba);
}

class PngTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string templ = (fs::temp_directory_path() / "mvcs-png-XXXXXX").string();
    ASSERT_NE(mkdtemp(templ.data()), nullptr);
    dir = templ;
  }
  void TearDown() override { fs::remove_all(dir); }
  fs::path dir;
};

TEST_F(PngTest, RoundTripsARender) {
  Mesh cube = test::load_mesh("meshes/igl_cube.off");
  RenderOptions o = small_options(View::iso);
  o.background = Rgba{10, 20, 30, 128};  // alpha survives too
  Image img = render({Panel{&cube, std::vector<Rgba>(cube.face_count(), kRed), {}, "cube"}}, {{kBlue, "b"}}, o);
  std::string bytes = encode_png(img);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  write_bytes(dir / "a.png", bytes);
  Image back = read_png(dir / "a.png");
  EXPECT_EQ(back.width, img.width);
  EXPECT_EQ(back.height, img.height);
  EXPECT_EQ(back.rgba, img.rgba);
  EXPECT_EQ(img.at(0, 0), (Rgba{10, 20, 30, 128}));
  EXPECT_EQ(encode_png(img), bytes);  // the same image, the same bytes
}

TEST_F(PngTest, BadImagesAndFilesAreRefused) {
  Image img{2, 2, std::vector<std::uint8_t>(16, 255)};
  Image bad{2, 2, std::vector<std::uint8_t>(3)};
  EXPECT_THROW(encode_png(bad), std::invalid_argument);
  EXPECT_THROW(encode_png(Image{}), std::invalid_argument);
  write_bytes(dir / "text.png", "not a png");
  EXPECT_THROW(read_png(dir / "text.png"), std::runtime_error);
  try {
    read_png(dir / "absent.png");
    ADD_FAILURE() << "read a file that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("absent.png"), std::string::npos) << e.what();
  }
  // A truncated PNG is refused, not half read.
  std::string bytes = encode_png(img);
  write_bytes(dir / "cut.png", bytes.substr(0, bytes.size() / 2));
  EXPECT_THROW(read_png(dir / "cut.png"), std::runtime_error);
}

TEST(ContactSheet, TilesAndShrinksKeepingAspect) {
  Image red{100, 50, {}}, blue{50, 100, {}};
  for (int i = 0; i < 100 * 50; ++i) {
    red.rgba.insert(red.rgba.end(), {230, 30, 30, 255});
    blue.rgba.insert(blue.rgba.end(), {30, 30, 230, 255});
  }
  Image sheet = contact_sheet({red, blue, red}, 2, 50, 50);
  EXPECT_EQ(sheet.width, 100);
  EXPECT_EQ(sheet.height, 100);
  // Red 100x50 becomes 50x25, centred in cell (0,0): white above and below.
  EXPECT_EQ(sheet.at(25, 25), (Rgba{230, 30, 30, 255}));
  EXPECT_EQ(sheet.at(25, 5), kWhite);
  EXPECT_EQ(sheet.at(25, 45), kWhite);
  // Blue 50x100 becomes 25x50 in cell (1,0): white left and right.
  EXPECT_EQ(sheet.at(75, 25), (Rgba{30, 30, 230, 255}));
  EXPECT_EQ(sheet.at(55, 25), kWhite);
  EXPECT_EQ(sheet.at(95, 25), kWhite);
  EXPECT_EQ(sheet.at(25, 75), (Rgba{230, 30, 30, 255}));  // third image, second row
  EXPECT_EQ(sheet.at(75, 75), kWhite);                     // empty cell
}

}  // namespace
}  // namespace mvcs::core::render
