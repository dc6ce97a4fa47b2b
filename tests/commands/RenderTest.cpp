// End-to-end `mvcs render`: work-tree files (in a repository or not, every format),
// PATH@REV from the history, every view, and the errors that exit 2.
#include <gtest/gtest.h>

#include "core/render/Image.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

using core::render::Image;
using core::render::read_png;
using core::render::Rgba;

constexpr Rgba kWhite{255, 255, 255, 255};

fs::path prusa(int v, const char* ext = "obj") {
  char name[16];
  std::snprintf(name, sizeof name, "%04d.%s", v, ext);
  return shared_data("histories/prusa-i3_x-carriage") / name;
}

size_t non_background(const Image& img, int rows) {
  size_t n = 0;
  for (int y = 0; y < std::min(rows, img.height); ++y)
    for (int x = 0; x < img.width; ++x) n += img.at(x, y) != kWhite;
  return n;
}

// The drawing below the title band (the title names the target, which differs).
std::vector<std::uint8_t> below_title(const Image& img) {
  const std::ptrdiff_t title = 36;
  return std::vector<std::uint8_t>(img.rgba.begin() + title * img.width * 4, img.rgba.end());
}

class RenderTest : public ::testing::Test {
 protected:
  // Runs render and returns the image it wrote to io/NAME.
  Image render_ok(const std::vector<std::string>& args, const std::string& name = "out.png",
                  const CliOptions& opts = {}) {
    std::vector<std::string> full{"render"};
    full.insert(full.end(), args.begin(), args.end());
    full.insert(full.end(), {"-o", (h.io() / name).string()});
    CliResult r = h.run(full, opts);
    EXPECT_EQ(r.exit, 0) << r.describe();
    if (r.exit != 0) return Image{};
    return read_png(h.io() / name);
  }
  // Runs render expecting exit 2, a message, and no image.
  CliResult render_fails(const std::vector<std::string>& args, const std::string& message,
                         const CliOptions& opts = {}) {
    std::vector<std::string> full{"render"};
    full.insert(full.end(), args.begin(), args.end());
    if (std::find(args.begin(), args.end(), "-o") == args.end())
      full.insert(full.end(), {"-o", (h.io() / "fail.png").string()});
    CliResult r = h.run(full, opts);
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, message)) << "wanted '" << message << "' in\n" << r.describe();
    EXPECT_FALSE(fs::exists(h.io() / "fail.png"));
    return r;
  }

  CliHarness h;
};

TEST_F(RenderTest, RendersAWorkFileOutsideARepository) {
  h.copy_shared("meshes/c3d_suzanne.obj", "suzanne.obj");
  Image img = render_ok({"suzanne.obj"});
  ASSERT_EQ(img.width, 1024);
  ASSERT_EQ(img.height, 768);
  EXPECT_NE(img.at(512, 384), kWhite);  // framed in the middle
  EXPECT_EQ(img.at(0, 0), kWhite);
  EXPECT_EQ(img.at(1023, 767), kWhite);
  EXPECT_GT(non_background(img, 700), 50000u);
}

TEST_F(RenderTest, EveryFormatAndAFileWithoutExtension) {
  h.copy_shared("meshes/igl_cube.off", "cube.off");
  h.copy_shared("meshes/c3d_horse.ply", "horse.ply");
  h.copy_in(prusa(3, "stl"), "part.stl");
  h.copy_shared("meshes/c3d_beetle.obj", "beetle");  // sniffed
  for (const char* f : {"cube.off", "horse.ply", "part.stl", "beetle"}) {
    SCOPED_TRACE(f);
    Image img = render_ok({f, "--size", "320x240"});
    EXPECT_EQ(img.width, 320);
    EXPECT_EQ(img.height, 240);
    EXPECT_GT(non_background(img, 200), 2000u);
  }
  // The STL and its merged-vertex OBJ draw the same shape.
  h.copy_in(prusa(3), "part.obj");
  Image stl = render_ok({"part.stl", "--size", "320x240", "--view", "front", "--no-edges"}, "stl.png");
  Image obj = render_ok({"part.obj", "--size", "320x240", "--view", "front", "--no-edges"}, "obj.png");
  EXPECT_EQ(below_title(stl), below_title(obj));
}

TEST_F(RenderTest, EachViewShowsTheMeshDifferently) {
  h.copy_shared("meshes/c3d_beast.obj", "beast.obj");
  std::vector<std::vector<std::uint8_t>> seen;
  for (const char* v : {"front", "side", "top", "iso"}) {
    SCOPED_TRACE(v);
    Image img = render_ok({"beast.obj", "--view", v, "--size", "400x300"}, std::string(v) + ".png");
    ASSERT_EQ(img.width, 400);
    EXPECT_GT(non_background(img, 260), 5000u);
    for (const auto& other : seen) EXPECT_NE(below_title(img), other);
    seen.push_back(below_title(img));
  }
  // The default view is iso.
  Image dflt = render_ok({"beast.obj", "--size", "400x300"}, "default.png");
  EXPECT_EQ(below_title(dflt), seen.back());
  CliResult help = h.run({"render", "--help"});
  EXPECT_EQ(help.exit, 0);
  EXPECT_TRUE(contains(help.out, "--view")) << help.out;
  EXPECT_TRUE(contains(help.out, "PATH@REV")) << help.out;
}

TEST_F(RenderTest, RendersStoredVersionsByRevision) {
  h.init();
  fs::create_directories(h.path("parts"));
  h.copy_in(prusa(1), "parts/x.obj");
  h.must({"add", "parts/x.obj"});
  h.must({"commit", "-q", "-m", "v1"});
  h.copy_in(prusa(14), "parts/x.obj");
  h.must({"add", "parts/x.obj"});
  h.must({"commit", "-q", "-m", "v14"});
  h.must({"tag", "first", "HEAD~1"});
  std::vector<std::string> ids = h.commit_ids();
  ASSERT_EQ(ids.size(), 2u);

  // The stored versions render like the files they came from.
  h.copy_in(prusa(1), "v1.obj");
  std::vector<std::string> small{"--size", "320x240", "--view", "iso"};
  auto with = [&](std::string target) {
    std::vector<std::string> a{std::move(target)};
    a.insert(a.end(), small.begin(), small.end());
    return a;
  };
  Image file1 = render_ok(with("v1.obj"), "file1.png");
  Image file14 = render_ok(with("parts/x.obj"), "file14.png");
  EXPECT_NE(below_title(file1), below_title(file14));
  for (const std::string& rev : std::vector<std::string>{"HEAD~1", "first", ids[1], ids[1].substr(0, 8), "@~1", "main^"}) {
    SCOPED_TRACE(rev);
    EXPECT_EQ(below_title(render_ok(with("parts/x.obj@" + rev), "rev.png")), below_title(file1));
  }
  EXPECT_EQ(below_title(render_ok(with("parts/x.obj@HEAD"), "head.png")), below_title(file14));
  EXPECT_EQ(below_title(render_ok(with("parts/x.obj@@"), "at.png")), below_title(file14));
  // Paths are relative to the current directory, like every command's.
  CliOptions in_parts;
  in_parts.cwd = "parts";
  EXPECT_EQ(below_title(render_ok(with("x.obj@first"), "sub.png", in_parts)), below_title(file1));
  // A deleted work file still renders from the history.
  h.remove("parts/x.obj");
  EXPECT_EQ(below_title(render_ok(with("parts/x.obj@HEAD"), "gone.png")), below_title(file14));
}

TEST_F(RenderTest, ErrorsExitTwoWithAMessage) {
  h.copy_shared("meshes/igl_cube.off", "cube.off");
  render_fails({"cube.off", "--view", "diagonal"}, "unknown view 'diagonal'");
  for (const char* size : {"0x10", "10x0", "640", "axb", "100000x10", "-5x10", "10x10x10", "64 x 48"}) {
    SCOPED_TRACE(size);
    render_fails({"cube.off", "--size", size}, "bad --size");
  }
  render_fails({"absent.obj"}, "'absent.obj' does not exist");
  render_fails({"cube.off@HEAD"}, "not an mvcs repository");  // no repository here
  h.write("notes.txt", "just text\n");
  render_fails({"notes.txt"}, "is not a mesh file");
  h.write("broken.obj", "v 0 0 0\nf 1 2 3\n");
  render_fails({"broken.obj"}, "broken.obj:2");
  fs::create_directories(h.path("dir"));
  render_fails({"dir"}, "is a directory");
  render_fails({"cube.off", "-o", (h.io() / "no" / "such" / "dir.png").string()}, "no directory");
  CliResult r = h.run({"render", "cube.off"});  // -o is required
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "--output")) << r.describe();

  h.init();
  h.must({"add", "cube.off", "notes.txt"});
  h.must({"commit", "-q", "-m", "one"});
  render_fails({"cube.off@nosuch"}, "nosuch");
  render_fails({"cube.off@HEAD~5"}, "HEAD~5");
  render_fails({"other.off@HEAD"}, "path 'other.off' does not exist in 'HEAD'");
  render_fails({"notes.txt@HEAD"}, "is not a mesh");
}

// mvcs loads libOSMesa only when it draws: with an unloadable libOSMesa.so.8 first on
// the library path, commands that draw nothing still run (a binary linked against it
// would not even start), and a picture fails with a message naming the library.
TEST_F(RenderTest, LoadsOsMesaOnlyToDraw) {
  h.copy_shared("meshes/igl_cube.off", "cube.off");
  fs::create_directories(h.io() / "lib");
  write_whole_file(h.io() / "lib" / "libOSMesa.so.8", "not a shared library\n");
  CliOptions broken;
  broken.env = {{"LD_LIBRARY_PATH", (h.io() / "lib").string()}};
  CliResult version = h.run({"--version"}, broken);
  EXPECT_EQ(version.exit, 0) << version.describe();
  h.init();
  h.must({"add", "cube.off"}, broken);
  h.must({"commit", "-q", "-m", "cube"}, broken);
  EXPECT_EQ(h.run({"status"}, broken).exit, 0);
  CliResult r = render_fails({"cube.off"}, "cannot draw: cannot load libOSMesa.so.8", broken);
  EXPECT_TRUE(contains(r.err, "mvcs: error:")) << r.describe();
  EXPECT_FALSE(contains(r.err, "fatal")) << r.describe();
  render_ok({"cube.off"});  // the real library, found on the system path
}

}  // namespace
}  // namespace mvcs::test
