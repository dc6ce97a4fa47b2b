// End-to-end revert: exact parent content when nothing changed since (boxship), face
// changes inverted on a later version (suzanne with faces deleted and added), and clean
// refusals (exit 1, nothing changed) when the inversion cannot apply.
#include <gtest/gtest.h>

#include <set>

#include "core/MeshFile.h"
#include "objects/MeshRecords.h"
#include "tests/ObjText.h"
#include "tests/SharedData.h"
#include "tests/commands/CliHarness.h"

namespace mvcs::test {
namespace {

core::Mesh parse(const fs::path& p) {
  return core::read_mesh(read_whole_file(p), core::MeshFormat::Obj, p.string());
}

// Suzanne's vertices and the faces not in `drop`, plus `extra` OBJ lines.
std::string suzanne_without(const std::set<size_t>& drop, const std::string& extra = "") {
  static core::Mesh m = parse(shared_data("meshes/c3d_suzanne.obj"));
  return obj_text(m, drop) + extra;
}

std::multiset<std::pair<uint64_t, uint64_t>> face_keys_of(const std::string& obj_text) {
  std::multiset<std::pair<uint64_t, uint64_t>> s;
  for (const auto& k : objects::face_keys(core::read_mesh(obj_text, core::MeshFormat::Obj, "x.obj"))) s.insert({k.high, k.low});
  return s;
}

class Revert : public ::testing::Test {
 protected:
  void commit_text(const std::string& text, const std::string& msg) {
    h.write("monkey.obj", text);
    h.must({"add", "monkey.obj"});
    h.must({"commit", "-q", "-m", msg});
  }
  void expect_unchanged(const std::string& head) {
    EXPECT_EQ(h.commit_ids()[0], head);
    EXPECT_TRUE(h.status_clean());
    CliResult f = h.run({"fsck"});
    EXPECT_EQ(f.exit, 0) << f.describe();
  }
  CliHarness h;
};

TEST_F(Revert, NothingChangedSinceRestoresTheParentExactly) {
  h.init();
  for (int step : {10, 60, 120}) {
    h.copy_in(boxship(step), "ship.obj");
    h.must({"add", "ship.obj"});
    h.must({"commit", "-q", "-m", "step " + std::to_string(step)});
  }
  auto ids = h.commit_ids();
  CliResult r = h.must({"revert", "HEAD"});
  EXPECT_TRUE(contains(r.out, "Revert \"step 120\"")) << r.out;
  CliResult eq = h.mesh_equal(boxship(60), h.path("ship.obj"), true);
  EXPECT_EQ(eq.exit, 0) << eq.describe();
  Json c = h.log_json({"-n", "1"}).at(0);
  EXPECT_EQ(c.at("message").get<std::string>(), "Revert \"step 120\"\n\nThis reverts commit " + ids[0] + ".\n");
  EXPECT_EQ(c.at("parents").at(0).get<std::string>(), ids[0]);
  EXPECT_TRUE(h.status_clean());
  // Reverting the revert gives step 120 back, exactly.
  h.must({"revert", "-q", "HEAD"});
  eq = h.mesh_equal(boxship(120), h.path("ship.obj"), true);
  EXPECT_EQ(eq.exit, 0) << eq.describe();
  // A commit that created a file: its revert deletes it.
  h.write("notes.txt", "hello\n");
  h.must({"add", "notes.txt"});
  h.must({"commit", "-q", "-m", "notes"});
  h.must({"revert", "-q", "HEAD"});
  EXPECT_FALSE(h.exists("notes.txt"));
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
}

TEST_F(Revert, InvertsAFaceChangeOnALaterVersion) {
  h.init();
  commit_text(suzanne_without({}), "v1");
  commit_text(suzanne_without({0, 1, 2, 3, 4}), "delete five");
  commit_text(suzanne_without({0, 1, 2, 3, 4, 300, 301}), "delete two more");
  CliResult r = h.must({"revert", "HEAD~1"});
  EXPECT_TRUE(contains(r.out, "monkey.obj: changed since, so its face change was inverted")) << r.out;
  EXPECT_TRUE(contains(r.out, "0 faces removed, 5 restored")) << r.out;
  EXPECT_EQ(face_keys_of(h.read("monkey.obj")), face_keys_of(suzanne_without({300, 301})));
  EXPECT_TRUE(h.status_clean());
  EXPECT_EQ(h.run({"fsck"}).exit, 0);
}

TEST_F(Revert, RefusesCleanlyWhenTheInversionCannotApply) {
  h.init();
  commit_text(suzanne_without({}), "v1");
  std::string tri = "v 10 0 0\nv 11 0 0\nv 10 1 0\nf -3 -2 -1\n";
  commit_text(suzanne_without({}, tri), "add a triangle");
  commit_text(suzanne_without({5}), "triangle gone, a face gone");
  h.write("notes.txt", "one\n");
  h.must({"add", "notes.txt"});
  h.must({"commit", "-q", "-m", "notes"});
  h.write("notes.txt", "two\n");
  h.must({"commit", "-q", "-a", "-m", "notes again"});
  std::string head = h.commit_ids()[0];

  CliResult r = h.run({"revert", "HEAD~3"});
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "monkey.obj: 1 of the faces the commit added are gone")) << r.err;
  EXPECT_TRUE(contains(r.err, "nothing was changed")) << r.err;
  expect_unchanged(head);
  r = h.run({"revert", "HEAD~1"});  // a blob changed since
  EXPECT_EQ(r.exit, kExitNo) << r.describe();
  EXPECT_TRUE(contains(r.err, "notes.txt: changed since")) << r.err;
  expect_unchanged(head);
  // Local changes in the way: refused, the file untouched.
  h.write("notes.txt", "local\n");
  r = h.run({"revert", "HEAD"});
  EXPECT_EQ(r.exit, kExitError) << r.describe();
  EXPECT_EQ(h.read("notes.txt"), "local\n");
  EXPECT_EQ(h.commit_ids()[0], head);
  EXPECT_EQ(h.run({"revert", "nosuch"}).exit, kExitError);
}

}  // namespace
}  // namespace mvcs::test
