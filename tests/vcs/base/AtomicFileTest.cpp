// AtomicFileWriter: pieces land in order and the file is replaced only by commit(); a
// writer dropped or failing leaves the old file and no temporary file; a write that fails
// (the file size limit, standing in for a full disk) is an Io error naming the file.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/resource.h>

#include <filesystem>
#include <string>

#include "tests/TestPath.h"
#include "vcs/base/AtomicFile.h"
#include "vcs/base/Error.h"

namespace mvcs::vcs {
namespace {
namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_test_path("atomic");
    fs::create_directories(dir_);
    target_ = dir_ / "part.obj";
    write_file_atomic(target_, "old\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  size_t files_in_dir() const {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_)) ++n;
    return n;
  }

  fs::path dir_, target_;
};

TEST_F(AtomicFileTest, PiecesLandInOrderAndOnlyCommitReplacesTheFile) {
  std::string expected;
  {
    AtomicFileWriter w(target_, false);
    for (int i = 0; i < 200; ++i) {
      std::string piece(size_t(1000 + i * 37), char('a' + i % 26));
      expected += piece;
      w.append(piece);
    }
    w.close();
    EXPECT_EQ(read_file(target_), "old\n");
    std::string joined;
    for (const std::string& p : w.pieces()) joined += p;
    EXPECT_EQ(joined, expected);
    w.commit();
  }
  EXPECT_EQ(read_file(target_), expected);
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(AtomicFileTest, AWriterDroppedWithoutCommitLeavesTheOldFile) {
  {
    AtomicFileWriter w(target_, false);
    w.append("new bytes that are never committed\n");
  }
  EXPECT_EQ(read_file(target_), "old\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(AtomicFileTest, AFailedWriteIsAnIoErrorAndLeavesTheOldFile) {
  // Over the file size limit write() fails with EFBIG (once SIGXFSZ is ignored), as it
  // would with ENOSPC on a full disk. ctest runs each test in a process of its own.
  ::signal(SIGXFSZ, SIG_IGN);
  rlimit limit{4096, 4096};
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &limit), 0);
  bool failed = false;
  try {
    AtomicFileWriter w(target_, false);
    for (int i = 0; i < 64; ++i) w.append(std::string(1024, 'x'));
    w.commit();
  } catch (const Error& e) {
    failed = true;
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_NE(std::string(e.what()).find("part.obj"), std::string::npos) << e.what();
  }
  rlimit none{RLIM_INFINITY, RLIM_INFINITY};
  ::setrlimit(RLIMIT_FSIZE, &none);
  EXPECT_TRUE(failed);
  EXPECT_EQ(read_file(target_), "old\n");
  EXPECT_EQ(files_in_dir(), 1u);
}

TEST_F(AtomicFileTest, AFileThatCannotBeCreatedIsAnIoError) {
  // Its directory is a file (which stops root too, unlike permissions).
  write_file_atomic(dir_ / "models", "a file, not a directory\n");
  try {
    AtomicFileWriter w(dir_ / "models" / "part.obj", false);
    ADD_FAILURE() << "created a file under a file";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Io);
    EXPECT_NE(std::string(e.what()).find("part.obj"), std::string::npos) << e.what();
  }
  EXPECT_EQ(read_file(target_), "old\n");
}

}  // namespace
}  // namespace mvcs::vcs
