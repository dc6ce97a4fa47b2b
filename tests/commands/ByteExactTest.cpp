// Every committed file comes back byte for byte: checkout, restore, clone and a stash
// round trip over the whole shared data, and files as real writers vary them.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "core/MeshFile.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Every mesh file of the shared data, as paths relative to it.
std::vector<std::string> shared_meshes() {
  std::vector<std::string> out;
  fs::path root = shared_dir() / "data";
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file() && core::format_from_path(e.path().string()))
      out.push_back(e.path().lexically_relative(root).generic_string());
  std::sort(out.begin(), out.end());
  return out;
}

// The files of `files` under `dir` that differ from their originals under `original`.
std::vector<std::string> differing(const fs::path& dir, const fs::path& original, const std::vector<std::string>& files) {
  std::vector<std::string> bad;
  for (const auto& f : files)
    if (!fs::exists(dir / f) || slurp(dir / f) != slurp(original / f)) bad.push_back(f);
  return bad;
}

std::string first_few(const std::vector<std::string>& v) {
  std::string s;
  for (size_t i = 0; i < v.size() && i < 5; ++i) s += v[i] + " ";
  return std::to_string(v.size()) + " files: " + s;
}

TEST(ByteExact, TheWholeSharedDataComesBackByteForByte) {
  CliHarness h;
  h.init();
  const std::vector<std::string> files = shared_meshes();
  ASSERT_GT(files.size(), 1000u);
  for (const auto& f : files) h.copy_shared(f, "data/" + f);
  h.must({"add", "data"});
  h.must({"commit", "-q", "-m", "every mesh"});
  const fs::path original = shared_dir() / "data";

  fs::remove_all(h.work() / "data");
  h.must({"restore", "data"});
  auto bad = differing(h.work() / "data", original, files);
  EXPECT_TRUE(bad.empty()) << "restore: " << first_few(bad);
  EXPECT_TRUE(h.status_clean());

  // Another branch without the files, and back: switch writes every file again.
  h.must({"switch", "-q", "-c", "empty"});
  h.must({"rm", "-q", "data"});
  h.must({"commit", "-q", "-m", "gone"});
  h.must({"switch", "-q", "main"});
  bad = differing(h.work() / "data", original, files);
  EXPECT_TRUE(bad.empty()) << "switch: " << first_few(bad);

  // A clone gives the same bytes.
  const fs::path clone = h.io() / "clone";
  h.must({"clone", "-q", h.work().string(), clone.string()});
  bad = differing(clone / "data", original, files);
  EXPECT_TRUE(bad.empty()) << "clone: " << first_few(bad);

  // Stash and pop edits of the OBJ files: both the committed and the edited bytes return.
  std::vector<std::string> objs;
  for (const auto& f : files)
    if (f.ends_with(".obj")) objs.push_back(f);
  const fs::path edited = h.io() / "edited";
  for (const auto& f : objs) {
    std::string b = slurp(original / f) + "# edited\r\n";
    fs::create_directories((edited / f).parent_path());
    std::ofstream(edited / f, std::ios::binary) << b;
    std::ofstream(h.work() / "data" / f, std::ios::binary) << b;
  }
  h.must({"stash", "-q"});
  bad = differing(h.work() / "data", original, files);
  EXPECT_TRUE(bad.empty()) << "stash: " << first_few(bad);
  h.must({"stash", "pop", "-q"});
  bad = differing(h.work() / "data", edited, objs);
  EXPECT_TRUE(bad.empty()) << "stash pop: " << first_few(bad);
  EXPECT_TRUE(h.run({"fsck"}).ok());
}

// Files as writers vary them: CRLF, a byte order mark, comments and odd spacing, a
// missing final newline, and Blender's exporters.
TEST(ByteExact, WriterVariantsComeBack) {
  CliHarness h;
  h.init();
  const std::string spot = slurp(shared_data("exports/spot_blender.obj"));
  std::string crlf;
  for (char c : spot) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  std::map<std::string, std::string> files = {
      {"crlf.obj", crlf},
      {"bom.obj", "\xEF\xBB\xBF" + spot},
      {"noise.obj", "# head\n\nv 0 0 0 # first\nv  1 0 0\nv 0\t1 0\n\n# mid\nf 1 2 3 \ns off\nf 3 2 1"},
      {"blender.ply", slurp(shared_data("exports/spot_blender_ascii.ply"))},
      {"blender_bin.ply", slurp(shared_data("exports/spot_blender_binary.ply"))},
      {"blender.stl", slurp(shared_data("exports/spot_blender_ascii.stl"))},
      {"blender_bin.stl", slurp(shared_data("exports/spot_blender.stl"))},
      {"zero.off", "OFF\n# zero-corner face\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n"},
      {"zero.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n"},
  };
  for (const auto& [name, bytes] : files) std::ofstream(h.work() / name, std::ios::binary) << bytes;
  h.must({"add", "."});
  h.must({"commit", "-q", "-m", "variants"});
  for (const auto& [name, bytes] : files) fs::remove(h.work() / name);
  h.must({"checkout", "HEAD", "--", "."});
  for (const auto& [name, bytes] : files) EXPECT_EQ(slurp(h.work() / name), bytes) << name;
  EXPECT_TRUE(h.status_clean());
  // Issue 14, item 2: zero-corner faces survive an edit, status, a commit and gc.
  for (const std::string name : {"zero.off", "zero.ply"}) {
    std::string edited = files.at(name);
    edited.replace(edited.find("1 0 0\n"), 6, "2 0 0\n");
    std::ofstream(h.work() / name, std::ios::binary) << edited;
  }
  EXPECT_EQ(h.status_json().at("unstaged").size(), 2u);
  h.must({"commit", "-q", "-a", "-m", "moved"});
  h.must({"gc", "-q"});
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
  h.must({"checkout", "HEAD~1", "--", "zero.off", "zero.ply"});
  for (const std::string name : {"zero.off", "zero.ply"}) EXPECT_EQ(slurp(h.work() / name), files.at(name)) << name;
}

}  // namespace
}  // namespace mvcs::test
