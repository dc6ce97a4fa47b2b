// End-to-end bad input: each malformed file or path is refused by `mvcs add` (or commit)
// with exit 2 and a clear message ("file:line: what" for text formats), and leaves the
// repository exactly as it was (status --json and log --json unchanged, fsck passes).
// Inputs the format contract accepts (CRLF, BOM, NaN/Inf) are checked to round-trip.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <random>
#include <regex>

#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

constexpr const char* kTriangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

class BadInputTest : public ::testing::Test {
 protected:
  // A repository with history and a staged change, so that "nothing changed" means
  // neither the log nor the index moved.
  void SetUp() override {
    h.init();
    h.copy_shared("meshes/igl_cube.off", "cube.off");
    ASSERT_EQ(h.run({"add", "cube.off"}).exit, 0);
    ASSERT_EQ(h.run({"commit", "-q", "-m", "cube"}).exit, 0);
    h.copy_shared("meshes/igl_2triangles.off", "staged.off");
    ASSERT_EQ(h.run({"add", "staged.off"}).exit, 0);
  }

  struct Snapshot {
    std::string status, log, branches, tags;
  };
  Snapshot snapshot() {
    return {h.run({"status", "--json"}).out, h.run({"log", "--json"}).out, h.run({"branch"}).out,
            h.run({"tag"}).out};
  }
  void expect_unchanged(const Snapshot& before) {
    Snapshot after = snapshot();
    EXPECT_EQ(before.status, after.status) << "the index or work tree state changed";
    EXPECT_EQ(before.log, after.log) << "the history changed";
    EXPECT_EQ(before.branches, after.branches);
    EXPECT_EQ(before.tags, after.tags);
    CliResult fsck = h.run({"fsck"});
    EXPECT_EQ(fsck.exit, 0) << fsck.describe();
  }

  // Writes `bytes` to `name`, runs `mvcs add name`, and expects a refusal whose message
  // contains `expect_in_message` (e.g. "bad.obj:4:"), with the repository unchanged.
  CliResult expect_add_refused(const std::string& name, std::string_view bytes, const std::string& expect_in_message,
                               const CliOptions& opts = {}) {
    h.write(name, bytes);
    Snapshot before = snapshot();
    CliResult r = h.run({"add", name}, opts);
    EXPECT_EQ(r.signal, 0) << "mvcs crashed\n" << r.describe();
    EXPECT_FALSE(r.timed_out) << r.describe();
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, expect_in_message)) << "expected '" << expect_in_message << "' in the message\n"
                                                    << r.describe();
    EXPECT_TRUE(r.out.empty()) << r.describe();
    expect_unchanged(before);
    // `add .` (the whole tree) refuses as well, and stages nothing else either.
    CliResult all = h.run({"add", "."}, opts);
    EXPECT_EQ(all.exit, kExitError) << all.describe();
    expect_unchanged(before);
    h.remove(name);
    return r;
  }

  // Commits `name`, deletes it, restores it; returns the restored bytes.
  std::string commit_and_restore(const std::string& name) {
    CliResult c = h.run({"commit", "-q", "-m", "add " + name});
    EXPECT_EQ(c.exit, 0) << c.describe();
    h.remove(name);
    CliResult r = h.run({"restore", name});
    EXPECT_EQ(r.exit, 0) << r.describe();
    std::string why;
    EXPECT_TRUE(h.status_clean(&why)) << "status not clean after restoring " << name << ": " << why;
    return h.exists(name) ? h.read(name) : "";
  }

  CliHarness h;
};

TEST_F(BadInputTest, ObjFaceIndexOutOfRange) {
  expect_add_refused("bad.obj", std::string(kTriangle) + "f 1 2 4\n", "bad.obj:4:");
}

TEST_F(BadInputTest, ObjFaceIndexZero) {
  expect_add_refused("bad.obj", std::string(kTriangle) + "f 0 1 2\n", "bad.obj:4:");
}

TEST_F(BadInputTest, ObjBadNegativeIndex) {
  expect_add_refused("bad.obj", std::string(kTriangle) + "f -1 -2 -4\n", "bad.obj:4:");
  // A negative index may only reach vertices defined so far.
  expect_add_refused("early.obj", "v 0 0 0\nf -1 -2 -3\nv 1 0 0\nv 0 1 0\n", "early.obj:2:");
}

TEST_F(BadInputTest, ObjIndexErrorsInTextureAndNormalSlots) {
  expect_add_refused("vt.obj", std::string(kTriangle) + "vt 0 0\nf 1/1 2/2 3/1\n", "vt.obj:5:");
  expect_add_refused("vn.obj", std::string(kTriangle) + "vn 0 0 1\nf 1//1 2//0 3//1\n", "vn.obj:5:");
  expect_add_refused("num.obj", std::string(kTriangle) + "f 1 2 x3\n", "num.obj:4:");
}

// A real mesh cut at several byte offsets: each cut either leaves a complete shorter file
// (then add succeeds and the file round-trips) or is refused with the file's name; never
// a crash, and the repository stays consistent either way.
TEST_F(BadInputTest, TruncatedFiles) {
  struct Source {
    const char* shared;
    const char* name;
  };
  const Source sources[] = {
      {"meshes/c3d_suzanne.obj", "cut.obj"},
      {"meshes/igl_halftunnel.off", "cut.off"},
      {"meshes/c3d_horse.ply", "cut.ply"},                       // binary PLY
      {"histories/prusa-i3_x-carriage/0003.stl", "cut.stl"},     // ASCII STL
  };
  std::mt19937 rng(20240611);  // fixed seed: reproducible cut points
  for (const auto& s : sources) {
    std::string whole = read_whole_file(shared_data(s.shared));
    ASSERT_GT(whole.size(), 1000u);
    std::vector<size_t> cuts{1, 7, whole.size() / 2, whole.size() - 1};
    for (int i = 0; i < 4; ++i) cuts.push_back(std::uniform_int_distribution<size_t>(1, whole.size() - 1)(rng));
    for (size_t cut : cuts) {
      SCOPED_TRACE(std::string(s.shared) + " cut at byte " + std::to_string(cut));
      h.write(s.name, std::string_view(whole).substr(0, cut));
      Snapshot before = snapshot();
      CliResult r = h.run({"add", s.name});
      ASSERT_EQ(r.signal, 0) << "mvcs crashed\n" << r.describe();
      ASSERT_FALSE(r.timed_out) << r.describe();
      if (r.exit == 0) {
        // Accepted: it must be staged and then round-trip like any mesh.
        Json st = h.status_json();
        bool staged = false;
        for (const auto& c : st.at("staged")) staged |= c.at("path").get<std::string>() == s.name;
        EXPECT_TRUE(staged) << h.run({"status", "--json"}).out;
        std::string name = s.name;
        std::string ext = name.substr(name.size() - 3);
        commit_and_restore(name);
        if (ext != "stl") {
          fs::path original = h.root() / ("accepted-original." + ext);  // outside the work tree
          write_whole_file(original, std::string_view(whole).substr(0, cut));
          CliResult eq = h.mesh_equal(original, h.path(name));
          EXPECT_EQ(eq.exit, 0) << eq.describe();
        }
        ASSERT_EQ(h.run({"rm", "-q", "-f", name}).exit, 0);
        ASSERT_EQ(h.run({"commit", "-q", "-m", "drop " + name}).exit, 0);
      } else {
        EXPECT_EQ(r.exit, kExitError) << r.describe();
        EXPECT_TRUE(contains(r.err, s.name)) << "the message must name the file\n" << r.describe();
        expect_unchanged(before);
      }
      h.remove(s.name);
      CliResult fsck = h.run({"fsck", "-q"});
      EXPECT_EQ(fsck.exit, 0) << fsck.describe();
    }
  }
}

std::string ply_header_claiming(const std::string& count) {
  return "ply\nformat ascii 1.0\nelement vertex " + count +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face 1\n"
         "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
}

std::string off_header_claiming_faces(const std::string& count) {
  return "OFF\n3 " + count + " 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
}

// 2^31 vertices would need tens of GiB: the header must be refused before allocating.
// The child runs with a 4 GiB address-space limit (far below what the claim needs, with
// room for the store's memory map) and must answer with a parse error, quickly.
TEST_F(BadInputTest, PlyHeaderClaimingHugeVertexCountFailsFast) {
  CliOptions opts;
  opts.address_space = uint64_t(4) << 30;
  opts.timeout_seconds = 20;
  auto t0 = std::chrono::steady_clock::now();
  CliResult r = expect_add_refused("huge.ply", ply_header_claiming("2147483648"), "huge.ply:3:", opts);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
  EXPECT_FALSE(contains(r.err, "out of memory")) << "refused by allocating, not by checking\n" << r.describe();
  // Just below 2^32 and far beyond: the same.
  expect_add_refused("huge2.ply", ply_header_claiming("4294967295"), "huge2.ply:3:", opts);
  expect_add_refused("huge3.ply", ply_header_claiming("18446744073709551615"), "huge3.ply:3:", opts);
  expect_add_refused("huge4.ply", ply_header_claiming("99999999999999999999999"), "huge4.ply:3:", opts);
}

TEST_F(BadInputTest, OffHeaderClaimingHugeFaceCountFailsFast) {
  CliOptions opts;
  opts.address_space = uint64_t(4) << 30;
  opts.timeout_seconds = 20;
  CliResult r = expect_add_refused("huge.off", off_header_claiming_faces("2147483648"), "huge.off:2:", opts);
  EXPECT_FALSE(contains(r.err, "out of memory")) << r.describe();
  // A count that fits the limit but not the bytes present.
  expect_add_refused("short.off", off_header_claiming_faces("1000000"), "short.off:", opts);
}

// The same refusals under a 1 GiB address-space limit: a malformed header must be
// rejected by the parser, not by running out of memory, even on a small machine.
TEST_F(BadInputTest, HugeHeadersRefusedUnderOneGiBAddressSpace) {
  CliOptions opts;
  opts.address_space = uint64_t(1) << 30;
  opts.timeout_seconds = 20;
  CliResult ply = expect_add_refused("huge.ply", ply_header_claiming("2147483648"), "huge.ply:3:", opts);
  EXPECT_TRUE(contains(ply.err, "2147483648")) << ply.describe();
  CliResult off = expect_add_refused("huge.off", off_header_claiming_faces("2147483648"), "huge.off:2:", opts);
  EXPECT_TRUE(contains(off.err, "2147483648")) << off.describe();
}

std::string binary_stl(uint32_t claimed, uint32_t actual) {
  std::string s(80, ' ');
  s.replace(0, 10, "binary stl");
  for (int k = 0; k < 4; ++k) s += char((claimed >> (8 * k)) & 0xFF);
  for (uint32_t t = 0; t < actual; ++t) {
    float v[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
    v[3] = float(t);
    s.append(reinterpret_cast<const char*>(v), sizeof v);
    s += std::string(2, '\0');
  }
  return s;
}

TEST_F(BadInputTest, BinaryStlCountDisagreesWithSize) {
  CliResult more = expect_add_refused("more.stl", binary_stl(5, 3), "more.stl");
  EXPECT_TRUE(contains(more.err, "5")) << "the message should give the claimed count\n" << more.describe();
  expect_add_refused("fewer.stl", binary_stl(2, 3), "fewer.stl");
  expect_add_refused("huge.stl", binary_stl(0xFFFFFFFFu, 1), "huge.stl");
  // The consistent file is fine.
  h.write("ok.stl", binary_stl(3, 3));
  CliResult ok = h.run({"add", "ok.stl"});
  EXPECT_EQ(ok.exit, 0) << ok.describe();
}

// Non-finite coordinates are data (docs/format.md "Non-finite coordinates"): accepted,
// stored bit for bit, and written back as text that parses to the same values.
TEST_F(BadInputTest, NanAndInfCoordinatesRoundTrip) {
  const std::string text =
      "v nan 0 0\nv inf -inf 0\nv 0 1 -nan\nv 1e308 -0 5e-324\nv -inf nan inf\n"
      "f 1 2 3\nf 1 3 4\nf 2 4 5\n";
  h.write("nan.obj", text);
  CliResult add = h.run({"add", "nan.obj"});
  ASSERT_EQ(add.exit, 0) << add.describe();
  std::string restored = commit_and_restore("nan.obj");
  auto coords = [](const std::string& t) {
    std::vector<uint64_t> bits;
    for (const auto& line : split_lines(t)) {
      if (line.rfind("v ", 0) != 0) continue;
      std::istringstream in(line.substr(2));
      for (std::string tok; in >> tok;) bits.push_back(std::bit_cast<uint64_t>(std::strtod(tok.c_str(), nullptr)));
    }
    return bits;
  };
  auto want = coords(text), got = coords(restored);
  ASSERT_EQ(want.size(), 15u);
  EXPECT_EQ(got, want) << "restored text:\n" << restored;
  EXPECT_TRUE(contains(restored, "nan")) << restored;
  EXPECT_TRUE(contains(restored, "-inf")) << restored;
  EXPECT_TRUE(contains(restored, "-nan")) << "the sign of a NaN is data\n" << restored;
}

// Binary files keep every bit of a float, signalling NaN payloads included.
TEST_F(BadInputTest, BinaryPlyNanPayloadsSurvive) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const uint32_t words[9] = {0x7fa00001u, 0, 0, 0x3f800000u, 0x7f800000u, 0xff800000u, 0, 0x3f800000u, 0xffc12345u};
  ply.append(reinterpret_cast<const char*>(words), sizeof words);
  ply += char(3);
  const int32_t face[3] = {0, 1, 2};
  ply.append(reinterpret_cast<const char*>(face), sizeof face);
  h.write("nan.ply", ply);
  ASSERT_EQ(h.run({"add", "nan.ply"}).exit, 0);
  std::string restored = commit_and_restore("nan.ply");
  size_t body = restored.find("end_header\n");
  ASSERT_NE(body, std::string::npos) << restored;
  body += 11;
  ASSERT_GE(restored.size(), body + sizeof words);
  uint32_t got[9];
  std::memcpy(got, restored.data() + body, sizeof got);
  for (int i = 0; i < 9; ++i) EXPECT_EQ(got[i], words[i]) << "float " << i << " changed its bits";
}

// Several-megabyte lines must not crash or hang: accepted, or refused with a message.
TEST_F(BadInputTest, MultiMegabyteComment) {
  std::string text = std::string(kTriangle) + "# " + std::string(6'000'000, 'x') + "\nf 1 2 3\n";
  h.write("longcomment.obj", text);
  CliOptions opts;
  opts.timeout_seconds = 30;
  Snapshot before = snapshot();
  CliResult r = h.run({"add", "longcomment.obj"}, opts);
  ASSERT_EQ(r.signal, 0) << r.describe();
  ASSERT_FALSE(r.timed_out) << r.describe();
  if (r.exit == 0) {
    commit_and_restore("longcomment.obj");
    write_whole_file(h.root() / "longcomment.obj", text);
    EXPECT_EQ(h.mesh_equal(h.root() / "longcomment.obj", h.path("longcomment.obj")).exit, 0);
    EXPECT_TRUE(contains(h.read("longcomment.obj"), std::string(6'000'000, 'x'))) << "the comment was dropped";
  } else {
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, "longcomment.obj:4:")) << r.describe();
    expect_unchanged(before);
  }
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

std::string one_huge_face(size_t corners, bool coincident) {
  std::string s;
  s.reserve(corners * 20);
  for (size_t i = 0; i < corners; ++i) {
    if (coincident) s += "v 0 0 0\n";
    else s += "v " + std::to_string(i % 1000) + " " + std::to_string(i / 1000) + " 0\n";
  }
  s += "f";
  for (size_t i = 1; i <= corners; ++i) s += " " + std::to_string(i);
  s += "\n";
  return s;
}

void expect_huge_face_handled(CliHarness& h, const std::string& name, bool coincident) {
  const size_t corners = 500'000;  // a face line of ~3.4 MB
  // The path already holds a small version, so the new one is stored as a delta against
  // it (which compares faces by their canonical records).
  h.write(name, std::string(kTriangle) + "f 1 2 3\n");
  ASSERT_EQ(h.run({"add", name}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "small " + name}).exit, 0);
  std::string text = one_huge_face(corners, coincident);
  h.write(name, text);
  CliOptions opts;
  opts.timeout_seconds = 15;  // a linear-time add takes well under a second
  auto t0 = std::chrono::steady_clock::now();
  CliResult r = h.run({"add", name}, opts);
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(r.timed_out) << "adding a single " << corners << "-corner face (" << text.size() / 1000000
                            << " MB, " << (coincident ? "coincident" : "distinct")
                            << " vertices) did not finish in " << opts.timeout_seconds << " s";
  ASSERT_EQ(r.signal, 0) << r.describe();
  EXPECT_LT(secs, 10) << "adding took " << secs << " s";
  if (r.exit == 0) {
    CliResult c = h.run({"commit", "-q", "-m", "huge face"}, opts);
    ASSERT_EQ(c.exit, 0) << c.describe();
    h.remove(name);
    CliResult rs = h.run({"restore", name}, opts);
    ASSERT_EQ(rs.exit, 0) << rs.describe();
    EXPECT_TRUE(h.read(name) == text) << "the restored file differs";
  } else {
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, name + ":")) << r.describe();
  }
  CliResult fsck = h.run({"fsck", "-q"}, opts);
  EXPECT_EQ(fsck.exit, 0) << fsck.describe();
}

TEST_F(BadInputTest, MultiMegabyteFaceLine) { expect_huge_face_handled(h, "hugeface.obj", false); }

// The same face over vertices that all sit at one position (a degenerate but valid
// polygon): finding the face's canonical start (its least rotation) must not become
// quadratic in the number of corners.
TEST_F(BadInputTest, MultiMegabyteFaceLineOverCoincidentVertices) {
  expect_huge_face_handled(h, "hugeface-coincident.obj", true);
}

TEST_F(BadInputTest, CrlfLineEndingsAccepted) {
  std::string lf = read_whole_file(shared_data("meshes/c3d_suzanne.obj"));
  std::string crlf;
  for (char c : lf) {
    if (c == '\n') crlf += '\r';
    crlf += c;
  }
  h.write("crlf.obj", crlf);
  CliResult add = h.run({"add", "crlf.obj"});
  ASSERT_EQ(add.exit, 0) << add.describe();
  std::string restored = commit_and_restore("crlf.obj");
  EXPECT_FALSE(restored.empty());
  EXPECT_EQ(h.mesh_equal(shared_data("meshes/c3d_suzanne.obj"), h.path("crlf.obj")).exit, 0);
  EXPECT_EQ(h.read("crlf.obj"), crlf) << "the CRLF file comes back with its line endings";
  // CRLF and LF files are the same mesh, but not the same file: an LF copy is a change
  // of the file that changes no face.
  h.write("crlf.obj", lf);
  std::string why;
  EXPECT_FALSE(h.status_clean(&why));
  Json st = h.status_json();
  ASSERT_EQ(st["unstaged"].size(), 1u) << why;
  EXPECT_EQ(st["unstaged"].at(0)["faces_added"].get<double>(), 0);
  EXPECT_EQ(st["unstaged"].at(0)["faces_removed"].get<double>(), 0);
  EXPECT_EQ(st["unstaged"].at(0)["same_mesh"].get<std::string>(), "formatting only");
  h.write("crlf.obj", crlf);
  EXPECT_TRUE(h.status_clean(&why)) << why;
  // Errors in CRLF files still name the right line.
  expect_add_refused("crlfbad.obj", "v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 9\r\n", "crlfbad.obj:4:");
}

TEST_F(BadInputTest, Utf8BomAccepted) {
  std::string plain = read_whole_file(shared_data("meshes/igl_cylinder.obj"));
  h.write("bom.obj", "\xEF\xBB\xBF" + plain);
  CliResult add = h.run({"add", "bom.obj"});
  ASSERT_EQ(add.exit, 0) << add.describe();
  commit_and_restore("bom.obj");
  EXPECT_EQ(h.mesh_equal(shared_data("meshes/igl_cylinder.obj"), h.path("bom.obj")).exit, 0);
  h.write("bom.off", "\xEF\xBB\xBF" + read_whole_file(shared_data("meshes/igl_cube.off")));
  CliResult off = h.run({"add", "bom.off"});
  EXPECT_EQ(off.exit, 0) << off.describe();
}

TEST_F(BadInputTest, NulByteInObj) {
  std::string text = std::string("v 0 0 0\nv 1 0") + '\0' + " 0\nv 0 1 0\nf 1 2 3\n";
  expect_add_refused("nul.obj", text, "nul.obj:2:");
  std::string in_comment = std::string("# ok\n# nul") + '\0' + "\n" + kTriangle + "f 1 2 3\n";
  expect_add_refused("nul2.obj", in_comment, "nul2.obj:2:");
}

TEST_F(BadInputTest, MtllibOutsideTheWorkTree) {
  CliResult r = expect_add_refused("mtl.obj", "mtllib ../../outside.mtl\n" + std::string(kTriangle) + "f 1 2 3\n",
                                   "mtllib");
  EXPECT_TRUE(contains(r.err, "mtl.obj")) << r.describe();
  expect_add_refused("abs.obj", "mtllib /etc/passwd.mtl\n" + std::string(kTriangle) + "f 1 2 3\n", "mtllib");
  h.write("sub/keep", "");
  expect_add_refused("sub/up.obj", "mtllib x/../../../up.mtl\n" + std::string(kTriangle) + "f 1 2 3\n", "mtllib");
  expect_add_refused("store.obj", "mtllib .mvcs/config\n" + std::string(kTriangle) + "f 1 2 3\n", "mtllib");
  // A library inside the work tree is fine, also one level up from a subdirectory.
  h.write("sub/ok.obj", "mtllib ../shared.mtl\n" + std::string(kTriangle) + "f 1 2 3\n");
  CliResult ok = h.run({"add", "sub/ok.obj"});
  EXPECT_EQ(ok.exit, 0) << ok.describe();
}

TEST_F(BadInputTest, AddOutsideTheWorkTreeOrIntoMvcsDirRefused) {
  write_whole_file(h.root() / "outside", "not in the repository\n");
  for (std::vector<std::string> args : std::vector<std::vector<std::string>>{
           {"add", "../outside"},
           {"add", (h.root() / "outside").string()},
           {"add", "sub/../../outside"},
           {"add", ".mvcs/config"},
           {"add", ".mvcs"},
           {"add", "./.mvcs/store"},
           {"add", h.path(".mvcs/config").string()},
       }) {
    Snapshot before = snapshot();
    CliResult r = h.run(args);
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_FALSE(r.err.empty()) << r.describe();
    expect_unchanged(before);
  }
  CliResult r = h.run({"add", "../outside"});
  EXPECT_TRUE(contains(r.err, "outside")) << r.describe();
  CliResult m = h.run({"add", ".mvcs/config"});
  EXPECT_TRUE(contains(m.err, ".mvcs")) << m.describe();
}

TEST_F(BadInputTest, EmptyCommitMessageRefused) {
  for (const std::string& msg : {std::string(""), std::string("   "), std::string("\n\n"), std::string(" \t\n")}) {
    SCOPED_TRACE("message '" + msg + "'");
    Snapshot before = snapshot();
    CliResult r = h.run({"commit", "-m", msg});
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    EXPECT_TRUE(contains(r.err, "empty")) << r.describe();
    expect_unchanged(before);
    CliResult e = h.run({"commit", "--allow-empty", "-m", msg});
    EXPECT_EQ(e.exit, kExitError) << e.describe();
    expect_unchanged(before);
  }
  // Without -m the editor opens; one that fails leaves everything as it was.
  CliOptions failing;
  failing.env = {{"MVCS_EDITOR", "false"}};
  Snapshot before = snapshot();
  CliResult none = h.run({"commit", "--allow-empty"}, failing);
  EXPECT_EQ(none.exit, kExitError) << none.describe();
  EXPECT_TRUE(contains(none.err, "problem with the editor 'false'")) << none.describe();
  expect_unchanged(before);
}

// A tracked mesh edited into something that does not parse (work in progress) is a
// modified file: like git, status still works and reports it; only staging it fails.
TEST_F(BadInputTest, UnparseableWorkFileDoesNotBreakStatus) {
  h.write("wip.obj", std::string(kTriangle) + "f 1 2 3\n");
  ASSERT_EQ(h.run({"add", "wip.obj"}).exit, 0);
  ASSERT_EQ(h.run({"commit", "-q", "-m", "wip"}).exit, 0);
  const std::string log_before = h.run({"log", "--json"}).out;
  h.write("wip.obj", std::string(kTriangle) + "f 1 2 3\nf 1 2 9\n");  // an index out of range

  CliResult st = h.run({"status"});
  EXPECT_EQ(st.exit, 0) << "status must not fail on a work file's content\n" << st.describe();
  EXPECT_TRUE(contains(st.out, "modified:") && contains(st.out, "wip.obj")) << st.describe();
  CliResult js = h.run({"status", "--json"});
  EXPECT_EQ(js.exit, 0) << js.describe();
  if (js.exit == 0) {
    Json s = Json::parse(js.out);
    ASSERT_EQ(s.at("unstaged").size(), 1u) << js.out;
    EXPECT_EQ(s.at("unstaged").at(0).at("path").get<std::string>(), "wip.obj");
    EXPECT_EQ(s.at("unstaged").at(0).at("status").get<std::string>(), "modified");
  }
  // Staging it is what fails, with the line.
  CliResult add = h.run({"add", "wip.obj"});
  EXPECT_EQ(add.exit, kExitError) << add.describe();
  EXPECT_TRUE(contains(add.err, "wip.obj:5:")) << add.describe();
  CliResult all = h.run({"commit", "-a", "-m", "broken"});
  EXPECT_EQ(all.exit, kExitError) << all.describe();
  EXPECT_EQ(h.run({"log", "--json"}).out, log_before);
  // rm refuses a file with local changes (and keeps it); rm --cached only needs the
  // index to match HEAD, which it does.
  CliResult rm = h.run({"rm", "wip.obj"});
  EXPECT_EQ(rm.exit, kExitError) << rm.describe();
  EXPECT_TRUE(h.exists("wip.obj"));
  CliResult cached = h.run({"rm", "--cached", "wip.obj"});
  EXPECT_EQ(cached.exit, 0) << "git rm --cached works whatever the work file holds\n" << cached.describe();
  EXPECT_TRUE(h.exists("wip.obj"));
  if (cached.exit == 0) {
    ASSERT_EQ(h.run({"restore", "--staged", "wip.obj"}).exit, 0);
  }
  // restore brings the committed version back.
  CliResult restore = h.run({"restore", "wip.obj"});
  EXPECT_EQ(restore.exit, 0) << restore.describe();
  EXPECT_EQ(h.status_json().at("unstaged").size(), 0u);
  EXPECT_EQ(h.run({"fsck", "-q"}).exit, 0);
}

TEST_F(BadInputTest, OtherFormatsReportTheLine) {
  expect_add_refused("bad.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", "bad.off:6:");
  expect_add_refused("bad.ply",
                     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                     "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n"
                     "3 0 1 5\n",
                     "bad.ply:13:");
  expect_add_refused("bad2.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_headr\n0\n",
                     "bad2.ply:");
  expect_add_refused("bad.stl", "solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 zero\n", "bad.stl:4:");
}

// Red team (issue 14, item 12): a path longer than the store holds failed with LMDB's
// MDB_BAD_VALSIZE, naming no file; `add` now refuses it with its name and the limit.
TEST_F(BadInputTest, PathLongerThanTheStoreHoldsRefusedAtAddWithItsName) {
  std::string dir(200, 'd');
  std::string path = dir + "/" + dir + "/" + dir + "/long.obj";  // 611 bytes
  CliResult r = expect_add_refused(path, kTriangle + std::string("f 1 2 3\n"), "long.obj' is 611 bytes long");
  EXPECT_TRUE(contains(r.err, "up to 510 bytes")) << r.describe();
  // One byte under the limit is stored and checked out again.
  std::string fits = dir + "/" + dir + "/" + std::string(510 - 2 * 201 - 4, 'f') + ".obj";
  ASSERT_EQ(fits.size(), 510u);
  h.write(fits, kTriangle + std::string("f 1 2 3\n"));
  h.must({"add", fits});
  h.must({"commit", "-q", "-m", "long path"});
  h.remove(fits);
  h.must({"restore", fits});
  EXPECT_TRUE(h.exists(fits));
}

// Red team (issue 14, item 12): a full disk read "object store: committing: Input/output
// error". Now the message says "no space left on device" and names the file system. The
// disk is a 3 MiB tmpfs in a mount namespace of the test's own (unshare -rm).
TEST_F(BadInputTest, FullDiskSaysSoAndNamesTheFileSystem) {
  fs::path mnt = h.root() / "small";
  fs::create_directories(mnt);
  std::mt19937 rng(7);
  std::string noise;
  for (int i = 0; i < 2 << 20; ++i) noise.push_back(char(rng()));
  write_whole_file(h.io() / "noise.bin", noise);  // incompressible: the store needs all of it
  std::string script = "mount -t tmpfs -o size=3m tmpfs '" + mnt.string() + "' && cd '" + mnt.string() +
                       "' && '" MVCS_BINARY "' init -q && cp '" + (h.io() / "noise.bin").string() +
                       "' . && '" MVCS_BINARY "' add noise.bin";
  CliResult r = h.run_program({"/usr/bin/unshare", "-rm", "/bin/sh", "-c", script});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_TRUE(contains(r.err, "no space left on device")) << r.describe();
  EXPECT_TRUE(contains(r.err, "file system mounted at " + mnt.string())) << r.describe();
}

// Red team (issue 14, item 13): a sparse 2 GiB .obj was read whole (2.1 GB of memory,
// 6-11 s) before its first NUL byte was refused. Now a text mesh (OBJ, OFF, ASCII PLY)
// is checked as it is read and refused at the first bad piece, here under a 1 GiB
// address-space limit.
TEST_F(BadInputTest, SparseHugeTextMeshesRefusedWithoutReadingThemWhole) {
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                          "property float z\nend_header\n0 0 0\n";
  for (auto [name, text] : std::vector<std::pair<std::string, std::string>>{
           {"huge.obj", "v 0 0 0\n"}, {"huge.off", "OFF\n1 0 0\n0 0 0\n"}, {"huge.ply", ply}}) {
    SCOPED_TRACE(name);
    fs::path huge = h.path(name);
    write_whole_file(huge, text);
    fs::resize_file(huge, uint64_t(2) << 30);
    Snapshot before = snapshot();
    CliOptions opts;
    opts.address_space = uint64_t(1) << 30;
    opts.timeout_seconds = 30;
    auto started = std::chrono::steady_clock::now();
    CliResult r = h.run({"add", name}, opts);
    double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_EQ(r.exit, kExitError) << r.describe();
    size_t line = 1 + size_t(std::count(text.begin(), text.end(), '\n'));
    EXPECT_TRUE(contains(r.err, name + ":" + std::to_string(line) + ": NUL byte in a text file (byte offset " +
                                    std::to_string(text.size()) + ")"))
        << r.describe();
    EXPECT_LT(took, 3.0) << "the file was read whole";
    expect_unchanged(before);
    h.remove(name);
  }
}

}  // namespace
}  // namespace mvcs::test
