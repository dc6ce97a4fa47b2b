// Deterministic random-mutation fuzzing of every reader: each mutated input must either
// parse and round-trip losslessly, or throw ParseError; never crash, hang, throw anything
// else, or allocate far beyond its size.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <typeinfo>

#include "core/MeshFile.h"
#include "core/geometry/MeshBuilder.h"
#include "tests/core/MeshTestSupport.h"

// Sanitizers reserve address space of their own, so the cap below is Linux-only and off
// under them.
#if defined(__linux__) && !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
#define MVCS_FUZZ_CAP_ADDRESS_SPACE 1
#include <sys/resource.h>
#endif

namespace mvcs::core {
namespace {

using test::read_file;
using test::shared_data;

// splitmix64: the same sequence on every platform, unlike std:: distributions.
class Rng {
 public:
  explicit Rng(uint64_t seed) : s_(seed) {}
  uint64_t next() {
    uint64_t z = (s_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  size_t below(size_t n) { return n ? size_t(next() % n) : 0; }

 private:
  uint64_t s_;
};

struct Seed {
  std::string name;
  MeshFormat format;
  std::string bytes;
};

// The first `faces` faces of a mesh and the vertices they use (in order of first use),
// with their columns: a small valid mesh of the same kind as a big shared one.
Mesh first_faces(const Mesh& m, size_t faces) {
  geometry::MeshBuilder s(m);
  for (size_t f = faces; f < m.face_count(); ++f) s.remove_face(uint32_t(f));
  return s.finish(geometry::MeshBuilder::Compaction::FirstUse);
}

Seed from_shared(const char* rel, size_t faces, std::optional<Encoding> encoding = std::nullopt) {
  MeshFormat format = *format_from_path(rel);
  Mesh m = read_mesh(read_file(shared_data() / rel), format, rel);
  Mesh s = first_faces(m, faces);
  if (encoding) s.encoding = *encoding;
  return {std::string(rel) + "[" + std::to_string(faces) + " faces]", format, write_mesh(s)};
}

Seed whole(const char* rel) { return {rel, *format_from_path(rel), read_file(shared_data() / rel)}; }

// An ASCII STL cut after `facets` facets and closed again.
Seed stl_prefix(const char* rel, size_t facets) {
  std::string s = read_file(shared_data() / rel);
  size_t at = 0;
  for (size_t i = 0; i < facets; ++i) at = s.find("endfacet", at) + 8;
  return {std::string(rel) + "[" + std::to_string(facets) + " facets]", MeshFormat::Stl,
          s.substr(0, at) + "\nendsolid OpenSCAD_Model\n"};
}

std::vector<Seed> seeds(MeshFormat format) {
  switch (format) {
    case MeshFormat::Obj:
      return {whole("histories/minetest_game_door_a/0001.obj"),
              whole("histories/minetest_game_chest_open/0003.obj"),
              {"handmade.obj", MeshFormat::Obj,
               "# comment \\\nmtllib a.mtl b.mtl\nv 0 0 0 1\nv 1 0 0 1\nv 0 1 0 0.5\nv 1 1 \\\n 0 1\n"
               "vt 0 0 0\nvt 1 1 1\nvn 0 0 1\no obj\ng a b\nusemtl m\ns 2\nf 1/1/1 2/2/1 3//1\n"
               "f -1 -2 -3 # inline\ng\ns off\nf 1/1 2/2 4/1\nl 1 2/1 3\nusemtl x\nl 4 1\n"}};
    case MeshFormat::Off:
      return {whole("meshes/igl_2triangles.off"),
              whole("meshes/igl_cube.off"),
              from_shared("meshes/c3d_homer.off", 24),
              {"handmade.off", MeshFormat::Off,
               "# c\nCOFF 4 3 6\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n1 1 1 9 9 9\n"
               "3 0 1 2 0.5 0.5 0.5 1\n4 0\n1\n2\n3\n1 3 # one corner\n"}};
    case MeshFormat::Ply:
      return {from_shared("meshes/c3d_horse.ply", 16, Encoding::Ascii),
              from_shared("meshes/c3d_horse.ply", 16, Encoding::BinaryLittleEndian),
              from_shared("meshes/c3d_horse.ply", 16, Encoding::BinaryBigEndian),
              {"tristrips.ply", MeshFormat::Ply,
               "ply\nformat ascii 1.0\ncomment strips\nelement vertex 5\nproperty float x\nproperty float y\n"
               "property float z\nproperty uchar red\nelement tristrips 2\nproperty list int int vertex_indices\n"
               "end_header\n0 0 0 1\n1 0 0 2\n0 1 0 3\n1 1 0 4\n2 2 2 5\n6 0 1 2 3 -1 4\n3 4 3 2\n"},
              {"lists.ply", MeshFormat::Ply,
               "ply\nformat ascii 1.0\nobj_info x\nelement face 2\nproperty list uchar uint vertex_index\n"
               "property list ushort double w\nelement vertex 3\nproperty double z\nproperty short y\n"
               "property uint x\nproperty char c\nend_header\n3 0 1 2 2 0.5 -nan\n1 2 0\n0.25 1 2 -3\n1 -2 3 4\n"
               "inf 3 4 127\n"}};
    case MeshFormat::Stl:
      return {stl_prefix("histories/prusa-i3_x-carriage/0001.stl", 12),
              stl_prefix("histories/mendel90_sturdy_x_carriage/0007.stl", 12),  // CRLF
              from_shared("histories/prusa-i3_x-carriage/0008.stl", 24)};
  }
  return {};
}

std::string printable(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 400)) {
    if (c == '\n') out += "\\n";
    else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7F) {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", static_cast<unsigned char>(c));
      out += b;
    } else out += c;
  }
  return s.size() > 400 ? out + "..." : out;
}

void mutate(std::string& s, Rng& rng) {
  static const char* kTokens[] = {"1e999",       "4294967296", "99999999999999999999",
                                  "-2147483649", "1e-400",     "nan",
                                  "-nan",        "inf",        "-1",
                                  "0",           "2147483647", "65536",
                                  "+",           "-",          "/",
                                  "//",          " # ",        "\\\n",
                                  "\r\n",        "1073741825", "2147483648"};
  static const char kBytes[] = {'\0', '\r', '\n', '\\', '#', '/', '-', '+', ' ', '\t', '.', 'e', '9', '\xFF'};
  size_t pos = rng.below(s.size() + 1);
  switch (rng.below(10)) {
    case 0:  // byte set to anything
      if (!s.empty()) s[rng.below(s.size())] = char(rng.next());
      break;
    case 1:  // bit flip
      if (!s.empty()) s[rng.below(s.size())] ^= char(1 << rng.below(8));
      break;
    case 2:  // truncation
      s.resize(pos);
      break;
    case 3: {  // inserted digits
      std::string d(1 + rng.below(20), '0');
      for (char& c : d) c = char('0' + rng.below(10));
      s.insert(pos, d);
      break;
    }
    case 4:  // a huge, special or structural token
      s.insert(pos, kTokens[rng.below(std::size(kTokens))]);
      break;
    case 5:
    case 6: {  // a line deleted or duplicated
      if (s.empty()) break;
      size_t b = s.rfind('\n', rng.below(s.size()));
      b = b == std::string::npos ? 0 : b + 1;
      size_t e = s.find('\n', b);
      e = e == std::string::npos ? s.size() : e + 1;
      if (rng.below(2)) s.erase(b, e - b);
      else s.insert(b, s.substr(b, e - b));
      break;
    }
    case 7:  // a significant byte
      s.insert(s.begin() + std::ptrdiff_t(pos), kBytes[rng.below(sizeof kBytes)]);
      break;
    case 8: {  // a 32-bit field overwritten (counts in binary data)
      static const uint32_t kWords[] = {0xFFFFFFFFu, 0x80000000u, 0x7FFFFFFFu, 0x40000001u, 0x00010000u, 3u};
      uint32_t w = rng.below(2) ? kWords[rng.below(std::size(kWords))] : uint32_t(rng.next());
      if (s.size() >= 4) std::memcpy(&s[rng.below(s.size() - 3)], &w, 4);
      break;
    }
    case 9: {  // a number near the start (where the counts are) replaced
      size_t from = rng.below(std::min<size_t>(s.size(), 256) + 1);
      size_t b = s.find_first_of("0123456789", from);
      if (b == std::string::npos) break;
      size_t e = s.find_first_not_of("0123456789", b);
      s.replace(b, (e == std::string::npos ? s.size() : e) - b, kTokens[rng.below(std::size(kTokens))]);
      break;
    }
  }
}

// Caps the address space while fuzzing, so an absurd allocation throws std::bad_alloc
// (reported as a failure) instead of going unnoticed on an overcommitting system.
class AddressSpaceCap {
 public:
  explicit AddressSpaceCap(size_t headroom) {
#ifdef MVCS_FUZZ_CAP_ADDRESS_SPACE
    if (getrlimit(RLIMIT_AS, &old_) != 0) return;
    FILE* f = std::fopen("/proc/self/statm", "r");
    unsigned long pages = 0;
    if (!f) return;
    bool ok = std::fscanf(f, "%lu", &pages) == 1;
    std::fclose(f);
    if (!ok) return;
    rlimit cap = old_;
    cap.rlim_cur = rlim_t(pages) * 4096 + headroom;
    if (old_.rlim_cur != RLIM_INFINITY && old_.rlim_cur < cap.rlim_cur) return;
    active_ = setrlimit(RLIMIT_AS, &cap) == 0;
#endif
  }
  ~AddressSpaceCap() {
#ifdef MVCS_FUZZ_CAP_ADDRESS_SPACE
    if (active_) setrlimit(RLIMIT_AS, &old_);
#endif
  }

 private:
#ifdef MVCS_FUZZ_CAP_ADDRESS_SPACE
  rlimit old_{};
#endif
  bool active_ = false;
};

// MVCS_FUZZ_SCALE=N runs N times as many iterations with other seeds, for long runs.
size_t fuzz_scale() {
  const char* e = std::getenv("MVCS_FUZZ_SCALE");
  return e && std::atoi(e) > 0 ? size_t(std::atoi(e)) : 1;
}

void fuzz(MeshFormat format, uint64_t seed, size_t iterations) {
  const size_t scale = fuzz_scale();
  iterations *= scale;
  if (scale > 1) seed ^= uint64_t(scale) << 32;
  std::vector<Seed> inputs = seeds(format);
  ASSERT_FALSE(inputs.empty());
  for (const Seed& s : inputs) {
    Mesh m = read_mesh(s.bytes, s.format, s.name);  // the seeds themselves are valid
    ASSERT_TRUE(test::round_trips(m, s.name));
  }
  Rng rng(seed);
  size_t parsed = 0, refused = 0;
  double slowest = 0;
  AddressSpaceCap cap(size_t(1) << 30);
  for (size_t i = 0; i < iterations; ++i) {
    const Seed& s = inputs[i % inputs.size()];
    std::string bytes = s.bytes;
    for (size_t k = 1 + rng.below(3); k > 0; --k) mutate(bytes, rng);
    auto t0 = std::chrono::steady_clock::now();
    try {
      Mesh m = read_mesh(bytes, format, "fuzz");
      ++parsed;
      size_t held = m.positions.capacity() * 8 + m.corner_vertices.capacity() * 4 + m.face_offsets.capacity() * 4;
      for (const Column& c : m.vertex_columns) held += c.values.capacity() * 8 + c.offsets.capacity() * 4;
      for (const Column& c : m.face_columns) held += c.values.capacity() * 8 + c.offsets.capacity() * 4;
      EXPECT_LE(held, 64 * bytes.size() + 65536) << s.name << " iteration " << i << ": " << printable(bytes);
      ::testing::AssertionResult ok = test::round_trips(m, s.name);
      EXPECT_TRUE(ok) << s.name << " iteration " << i << ": " << printable(bytes);
      if (!ok) return;
    } catch (const ParseError&) {
      ++refused;
    } catch (const std::exception& e) {
      ADD_FAILURE() << s.name << " iteration " << i << ": " << typeid(e).name() << " " << e.what() << "\n"
                    << printable(bytes);
      return;
    }
    slowest = std::max(slowest, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  EXPECT_LT(slowest, 1.0) << "one parse took " << slowest << " s";
  // Both outcomes must actually occur, or the mutations are not exercising the parser.
  EXPECT_GT(parsed, iterations / 20);
  EXPECT_GT(refused, iterations / 20);
}

// Every prefix of every seed: a text cut where the rest is still a complete file may
// parse (and must then round-trip); any other cut must be a ParseError.
TEST(MeshFuzz, EveryTruncation) {
  for (MeshFormat format : {MeshFormat::Obj, MeshFormat::Off, MeshFormat::Ply, MeshFormat::Stl}) {
    for (const Seed& s : seeds(format)) {
      size_t parsed = 0;
      for (size_t cut = 0; cut < s.bytes.size(); ++cut) {
        std::string_view prefix(s.bytes.data(), cut);
        try {
          Mesh m = read_mesh(prefix, format, s.name);
          ++parsed;
          ASSERT_TRUE(test::round_trips(m, s.name)) << "cut at " << cut;
        } catch (const ParseError&) {
        }
      }
      if (format != MeshFormat::Obj) {
        EXPECT_LT(parsed, s.bytes.size() / 4) << s.name;
      }
    }
  }
}

TEST(MeshFuzz, Obj) { fuzz(MeshFormat::Obj, 0x0B1Eull, 20000); }
TEST(MeshFuzz, Off) { fuzz(MeshFormat::Off, 0x0FFull, 20000); }
TEST(MeshFuzz, Ply) { fuzz(MeshFormat::Ply, 0x91Aull, 25000); }
TEST(MeshFuzz, Stl) { fuzz(MeshFormat::Stl, 0x5717ull, 15000); }

}  // namespace
}  // namespace mvcs::core
