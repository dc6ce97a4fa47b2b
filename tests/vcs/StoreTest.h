// The fixture of library tests that run on both stores: a fresh work tree under the
// temporary directory with a repository whose store is LMDB (parameter true) or in
// memory (false), removed after the test.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <optional>
#include <string>

#include "vcs/repo/Repository.h"

namespace mvcs::vcs {

class StoreTest : public ::testing::TestWithParam<bool> {
 protected:
  void SetUp() override {
    work_ = std::filesystem::temp_directory_path() /
            ("mvcs-" + std::string(::testing::UnitTest::GetInstance()->current_test_suite()->name()) + "-" +
             std::to_string(::getpid()) + "-" + std::to_string(GetParam()) + "-" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(work_);
    std::filesystem::create_directories(work_);
    repo_.emplace(GetParam() ? Repository::init(work_) : Repository::in_memory(work_));
  }
  void TearDown() override {
    repo_.reset();
    std::filesystem::remove_all(work_);
  }

  std::filesystem::path work_;
  std::optional<Repository> repo_;
};

}  // namespace mvcs::vcs
