// The one path-matching rule: whole components, "" for the whole tree.
#include <gtest/gtest.h>

#include "vcs/worktree/PathSpec.h"

namespace mvcs::vcs {
namespace {

TEST(PathSpec, MatchesTheFileOrWhatLiesBelowByWholeComponents) {
  EXPECT_TRUE(path_matches("ship.obj", "ship.obj"));
  EXPECT_TRUE(path_matches("parts/hull.obj", "parts"));
  EXPECT_TRUE(path_matches("parts/deck/rail.obj", "parts/deck"));
  EXPECT_FALSE(path_matches("partsbin/hull.obj", "parts"));
  EXPECT_FALSE(path_matches("parts", "parts/hull.obj"));
  EXPECT_FALSE(path_matches("ship.obj.bak", "ship.obj"));
  EXPECT_TRUE(path_matches("anything/at/all", ""));
}

TEST(PathSpec, BelowIsStrict) {
  EXPECT_TRUE(path_below("parts/hull.obj", "parts"));
  EXPECT_FALSE(path_below("parts", "parts"));
  EXPECT_FALSE(path_below("partsbin/x", "parts"));
  EXPECT_TRUE(path_below("x", ""));
  EXPECT_FALSE(path_below("", ""));
}

TEST(PathSpec, AnyOfSeveralAndNoneMeansAll) {
  EXPECT_TRUE(path_matches_any("a/b.obj", {}));
  EXPECT_TRUE(path_matches_any("a/b.obj", {"c", "a"}));
  EXPECT_FALSE(path_matches_any("a/b.obj", {"c", "a/b"}));
}

}  // namespace
}  // namespace mvcs::vcs
