// Issue 14, item 1: a damaged store never reaches the user as a wrong file. The attack:
// bytes under an object's id that decode fine but are another object's (what a bit
// flip that zstd still inflates, or a torn copy, gives). Every object read that reaches
// a work file, stdout or a diff is hashed against its id, so checkout, restore, show
// and diff stop with "corrupt", naming the path, exit 2, and write nothing.
#include <gtest/gtest.h>

#include "objects/ObjectId.h"
#include "tests/commands/CliHarness.h"
#include "vcs/repo/RepoTransaction.h"
#include "vcs/repo/Repository.h"
#include "vcs/store/FlatTree.h"

namespace mvcs::test {
namespace {

// Puts the stored bytes of `from`'s entry under the id of `victim`'s entry in HEAD.
void swap_object(const fs::path& work, const std::string& victim, const std::string& from) {
  vcs::Repository repo = vcs::Repository::open(work);
  vcs::RepoTransaction t(repo, true);
  vcs::FlatTree files = vcs::read_commit_files(t.store, t.refs.resolve(vcs::kHead));
  const vcs::FileEntry& v = files.at(victim);
  vcs::StoredObject o = t.store.read(files.at(from).id);
  t.store.put_with_id(v.id, o.type, o.bytes);
  t.commit();
}

class CorruptReadTest : public ::testing::Test {
 protected:
  CliHarness h;
  void SetUp() override {
    h.must({"init", "-q"});
    h.copy_shared("meshes/c3d_suzanne.obj", "a.obj");
    h.copy_shared("meshes/igl_cube.off", "b.off");
    h.write("notes.txt", "first\n");
    h.write("other.txt", "second\n");
    h.must({"add", "."});
    h.must({"commit", "-q", "-m", "one"});
  }
};

TEST_F(CorruptReadTest, AMeshWhoseDeltaIsAnotherObjectIsNeverWritten) {
  swap_object(h.work(), "a.obj", "b.off");
  fs::remove(h.path("a.obj"));
  CliResult r = h.run({"restore", "a.obj"});
  EXPECT_EQ(r.exit, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("corrupt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("a.obj"), std::string::npos) << r.err;
  EXPECT_FALSE(h.exists("a.obj"));

  r = h.run({"show", "HEAD:a.obj"});
  EXPECT_EQ(r.exit, 2) << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_NE(r.err.find("corrupt"), std::string::npos) << r.err;

  r = h.run({"fsck"});
  EXPECT_EQ(r.exit, 1) << r.out << r.err;
}

TEST_F(CorruptReadTest, ABlobThatIsAnotherBlobIsNeverWritten) {
  swap_object(h.work(), "notes.txt", "other.txt");
  fs::remove(h.path("notes.txt"));
  CliResult r = h.run({"checkout", "--", "notes.txt"});
  EXPECT_EQ(r.exit, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("notes.txt"), std::string::npos) << r.err;
  EXPECT_FALSE(h.exists("notes.txt"));
  EXPECT_EQ(h.run({"show", "HEAD:notes.txt"}).exit, 2);
}

TEST_F(CorruptReadTest, ADiffAgainstADamagedVersionStops) {
  std::string a = h.read("a.obj");
  size_t face = a.find("\nf ") + 1;
  h.write("a.obj", a.substr(0, face) + a.substr(a.find('\n', face) + 1));  // drops a face
  h.must({"commit", "-q", "-a", "-m", "two"});
  EXPECT_EQ(h.run({"diff", "HEAD~1", "HEAD", "--", "a.obj"}).exit, 1);
  swap_object(h.work(), "a.obj", "b.off");
  CliResult r = h.run({"diff", "HEAD~1", "HEAD", "--", "a.obj"});
  EXPECT_EQ(r.exit, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("corrupt"), std::string::npos) << r.err;
}

TEST_F(CorruptReadTest, ShowRevPathGivesTheCommittedBytes) {
  std::string a = h.read("a.obj");
  h.write("a.obj", "# edited\n" + a);
  CliResult r = h.must({"show", "HEAD:a.obj"});
  EXPECT_EQ(r.out, a);
  EXPECT_EQ(h.must({"show", "HEAD:notes.txt"}).out, "first\n");
  fs::create_directories(h.path("sub"));
  EXPECT_EQ(h.must({"show", "HEAD:../notes.txt"}, {.cwd = "sub"}).out, "first\n");
  r = h.run({"show", "HEAD:missing.obj"});
  EXPECT_EQ(r.exit, 2);
  EXPECT_NE(r.err.find("missing.obj"), std::string::npos) << r.err;
  EXPECT_EQ(h.run({"show", "nosuchrev:a.obj"}).exit, 2);
}

}  // namespace
}  // namespace mvcs::test
