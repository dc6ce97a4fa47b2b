// A path of the test's own under the temporary directory, for library tests that need a
// store or a file on disk: "mvcs-PREFIX-PID-TEST", with whatever an earlier run left
// there removed. The caller creates what it needs there and removes it in TearDown.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

namespace mvcs::test {

inline std::filesystem::path fresh_test_path(const std::string& prefix) {
  std::filesystem::path p = std::filesystem::temp_directory_path() /
                            ("mvcs-" + prefix + "-" + std::to_string(::getpid()) + "-" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::filesystem::remove_all(p);
  return p;
}

}  // namespace mvcs::test
