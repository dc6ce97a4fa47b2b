#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <utility>

#include "core/MeshFile.h"
#include "core/layout/FileLayout.h"
#include "core/layout/NumberStyle.h"
#include "objects/LayoutCodec.h"
#include "tests/SharedData.h"

namespace mvcs::core::layout {
namespace {

namespace fs = std::filesystem;
using test::read_file;
using test::shared_data;

std::vector<fs::path> shared_mesh_files() {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(shared_data()))
    if (e.is_regular_file() && format_from_path(e.path().string())) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

FileLayout codec_round_trip(const FileLayout& l) {
  objects::ByteWriter w;
  objects::encode_layout(w, l);
  objects::ByteReader r(w.bytes(), "layout");
  FileLayout back = objects::decode_layout(r);
  r.expect_done();
  return back;
}

// Pieces written through a sink (write_mesh() with one), and how many there were.
std::pair<std::string, size_t> through_sink(const Mesh& m, const FileLayout& l) {
  std::string joined;
  size_t pieces = 0;
  write_mesh(m, l, LayoutFit::Own, [&](std::string_view piece) {
    EXPECT_FALSE(piece.empty());
    joined += piece;
    ++pieces;
  });
  return {joined, pieces};
}

size_t files_in_several_pieces = 0;

// Parses `bytes`, extracts the layout, and checks that it gives back the bytes, also
// after the layout's storage encoding and through a sink.
FileLayout expect_exact(const std::string& bytes, MeshFormat format, const std::string& name) {
  Mesh m = read_mesh(bytes, format, name);
  FileLayout l = extract_layout(bytes, m);
  EXPECT_EQ(write_mesh(m, l, LayoutFit::Own), bytes) << name;
  auto [joined, pieces] = through_sink(m, l);
  EXPECT_EQ(joined, bytes) << name;
  files_in_several_pieces += pieces > 1;
  // A file's own numbers read back in its styles, so the checked write agrees.
  EXPECT_EQ(write_mesh(m, l, LayoutFit::Adapted), bytes) << name;
  FileLayout back = codec_round_trip(l);
  EXPECT_EQ(back, l) << name;
  EXPECT_EQ(write_mesh(m, back, LayoutFit::Own), bytes) << name;
  return l;
}

TEST(FileLayout, EveryFileOfTheSharedDataComesBackByteForByte) {
  size_t files = 0, verbatim = 0;
  for (const fs::path& p : shared_mesh_files()) {
    std::string bytes = read_file(p);
    FileLayout l = expect_exact(bytes, *format_from_path(p.string()), p.string());
    verbatim += l.verbatim;
    ++files;
  }
  EXPECT_GT(files, 1000u);
  // The regular forms cover every writer in the data: none needs its bytes kept whole.
  EXPECT_EQ(verbatim, 0u);
  // The large ones were handed on in pieces as they were written.
  EXPECT_GT(files_in_several_pieces, 0u);
}

TEST(FileLayout, ASinkGetsVerbatimAndCanonicalFilesInOnePiece) {
  const Mesh m = read_mesh(read_file(shared_data() / "meshes/c3d_suzanne.obj"), MeshFormat::Obj, "suzanne.obj");
  FileLayout verbatim;
  verbatim.verbatim = true;
  verbatim.literals = {"any bytes at all\n"};
  verbatim.items = {{Item::Kind::Literal, 0, 0}};
  EXPECT_EQ(through_sink(m, verbatim), std::make_pair(std::string("any bytes at all\n"), size_t(1)));
  EXPECT_EQ(through_sink(m, FileLayout{}), std::make_pair(write_mesh(m), size_t(1)));
}

TEST(FileLayout, WriterStylesCostAFewBytes) {
  // Blender's exporters, Meshlab, OpenSCAD's %g with MSVC exponents, libigl's OFF.
  for (const char* f : {"exports/spot_blender.obj", "exports/spot_blender_ascii.ply", "exports/spot_blender_ascii.stl",
                        "exports/spot_blender_binary.ply", "exports/spot_blender.stl", "workflows/boxship/0100.obj",
                        "histories/prusa-i3_x-carriage/0013.stl", "meshes/c3d_homer.off", "meshes/c3d_beast.obj"}) {
    fs::path p = shared_data() / f;
    std::string bytes = read_file(p);
    FileLayout l = expect_exact(bytes, *format_from_path(p.string()), p.string());
    objects::ByteWriter w;
    objects::encode_layout(w, l);
    EXPECT_LT(w.size(), 400u) << f;
    EXPECT_TRUE(l.exceptions.empty()) << f;
  }
}

std::string to_crlf(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\n') out += '\r';
    out += c;
  }
  return out;
}

// Comments, blank lines and odd spacing dropped in at random lines (of a PLY's body: its
// header has no room for them).
std::string with_noise(const std::string& s, unsigned seed, bool comments) {
  std::mt19937 rng(seed);
  size_t start = s.starts_with("ply") ? s.find("end_header\n") + 11 : 0;
  std::string out = s.substr(0, start);
  while (start < s.size()) {
    size_t nl = s.find('\n', start);
    size_t end = nl == std::string::npos ? s.size() : nl + 1;
    std::string line = s.substr(start, end - start);
    int r = int(rng() % 40);
    if (comments && r == 0) out += "# a note\n";
    if (r == 1) out += "\n";
    if (r == 2 && line.size() > 2) line.insert(line.size() - 1, "  ");  // trailing blanks
    if (r == 3 && line.find(' ') != std::string::npos) line.replace(line.find(' '), 1, "\t");
    out += line;
    start = end;
  }
  return out;
}

TEST(FileLayout, LineEndingsBomCommentsAndSpacingComeBack) {
  for (const char* f : {"exports/spot_blender.obj", "meshes/c3d_suzanne.obj", "meshes/igl_halftunnel.off",
                        "exports/spot_blender_ascii.ply", "histories/mendel90_sturdy_x_carriage/0001.stl"}) {
    fs::path p = shared_data() / f;
    const MeshFormat format = *format_from_path(p.string());
    std::string bytes = read_file(p);
    FileLayout crlf = expect_exact(to_crlf(bytes), format, std::string(f) + " (CRLF)");
    EXPECT_EQ(crlf.eol, "\r\n");
    EXPECT_TRUE(crlf.exceptions.empty()) << f;
    if (format == MeshFormat::Obj || format == MeshFormat::Off) {
      expect_exact("\xEF\xBB\xBF" + bytes, format, std::string(f) + " (BOM)");
      expect_exact(with_noise(bytes, 7, true), format, std::string(f) + " (comments)");
    }
    expect_exact(with_noise(bytes, 11, false), format, std::string(f) + " (spacing)");
    // A file that lost its last end of line.
    expect_exact(bytes.substr(0, bytes.size() - 1), format, std::string(f) + " (no final newline)");
  }
}

TEST(FileLayout, ObjStatementsAndIndexFormsComeBack) {
  const std::string obj =
      "# exported\r\nmtllib a.mtl\no Body\nv 1.000000 2.000000 3.000000\nv -0.500000 0.000000 1e-08\n"
      "v 0.25 0.5 0.75\nvt 0.1 0.2\nvt 0.3 0.4\nvn 0 0 1\ng left\nusemtl skin\ns off\nf 1/1/1 2/2/1 3/1/1\n"
      "s 1\nf -1/-1 -2/-2 -3/-1\nl 1 2\ng\nf 1//1 2//1 3//1 # inline\n";
  expect_exact(obj, MeshFormat::Obj, "statements.obj");
}

TEST(FileLayout, PlyTristripsComeBack) {
  fs::path p = shared_data() / "meshes/c3d_igea.ply";
  FileLayout l = expect_exact(read_file(p), MeshFormat::Ply, p.string());
  EXPECT_FALSE(l.strips.empty());
  EXPECT_FALSE(l.verbatim);
}

TEST(FileLayout, ZeroCornerFacesComeBack) {
  expect_exact("OFF\n3 2 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n", MeshFormat::Off, "zero.off");
  expect_exact("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
               "element face 2\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n",
               MeshFormat::Ply, "zero.ply");
}

TEST(FileLayout, NumberStylesSpellLikePrintf) {
  using K = NumberStyle::Kind;
  EXPECT_EQ(format(0.10578, {K::Fixed, 6, 2}), "0.105780");
  EXPECT_EQ(format(-2.22045e-16, {K::General, 6, 3}), "-2.22045e-016");
  EXPECT_EQ(format(-2.22045e-16, {K::General, 6, 2}), "-2.22045e-16");
  EXPECT_EQ(format(1234567.0, {K::General, 6, 2}), "1.23457e+06");
  EXPECT_EQ(format(1.5, {K::Scientific, 3, 2}), "1.500e+00");
  EXPECT_EQ(format(-0.0, {K::Fixed, 4, 2}), "-0.0000");
  EXPECT_EQ(format(0.1, {K::Shortest, 0, 2}), "0.1");
  std::vector<NumberSample> samples{{"0.105780", 0.10578}, {"1.000000", 1.0}, {"-0.500000", -0.5}};
  EXPECT_EQ(detect(samples), (NumberStyle{K::Fixed, 6, 2}));
  samples = {{"41.854476928700002", 41.8544769287}, {"25.5624408722", 25.5624408722}};
  EXPECT_EQ(detect(samples), (NumberStyle{K::General, 17, 2}));
}

TEST(FileLayout, AMeshBuiltFromAnotherKeepsItsLayoutAndReadsBackAsItself) {
  fs::path p = shared_data() / "exports/spot_blender.obj";
  std::string bytes = read_file(p);
  Mesh m = read_mesh(bytes, MeshFormat::Obj, p.string());
  FileLayout l = extract_layout(bytes, m);
  // Move a vertex and add a face in a new group: the writer states the group itself.
  m.positions[0] += 0.25;
  uint32_t group = uint32_t(m.names.size());
  m.names.push_back("added");
  if (m.face_groups.empty()) m.face_groups.assign(m.face_count(), kNone);
  m.corner_vertices.insert(m.corner_vertices.end(), {0, 1, 2});
  if (!m.corner_texcoords.empty()) m.corner_texcoords.insert(m.corner_texcoords.end(), 3, kNone);
  if (!m.corner_normals.empty()) m.corner_normals.insert(m.corner_normals.end(), 3, kNone);
  m.face_offsets.push_back(uint32_t(m.corner_vertices.size()));
  for (auto* v : {&m.face_objects, &m.face_materials})
    if (!v->empty()) v->push_back(v->back());
  if (!m.face_smoothing.empty()) m.face_smoothing.push_back(m.face_smoothing.back());
  m.face_groups.push_back(group);
  std::string out = write_mesh(m, l);
  EXPECT_EQ(read_mesh(out, MeshFormat::Obj, "built.obj"), m);
  // Every line but the moved vertex's and the new ones is the file's own.
  size_t same = 0, lines = 0;
  for (size_t a = 0, b = 0; a < bytes.size() && b < out.size(); ++lines) {
    size_t ea = bytes.find('\n', a), eb = out.find('\n', b);
    same += bytes.compare(a, ea - a, out, b, eb - b) == 0;
    a = ea + 1;
    b = eb + 1;
  }
  EXPECT_GE(same + 1, lines);
}

}  // namespace
}  // namespace mvcs::core::layout
