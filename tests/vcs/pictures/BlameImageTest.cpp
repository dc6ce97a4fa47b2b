// The blame picture's legend dates each commit as `log` does: in its author's zone.
#include <gtest/gtest.h>

#include "objects/SignatureDate.h"
#include "vcs/pictures/BlameImage.h"

namespace mvcs::vcs {
namespace {

TEST(BlameImage, LegendDatesAreTheAuthorsLocalDay) {
  Blame b;
  b.history_steps = 2;
  for (int k = 0; k < 2; ++k) {
    BlameCommit c;
    c.id.bytes[0] = uint8_t(0xa0 + k);
    c.step = size_t(k);
    c.faces = 1;
    c.commit.message = "step " + std::to_string(k) + "\n";
    b.commits.push_back(c);
    b.face_commit.push_back(uint32_t(k));
  }
  // 22:13 UTC on Nov 14 is already Nov 15 in +0200, and still Nov 14 in -0800.
  b.commits[0].commit.author = {"East", "e@x", 1700000000, 120};
  b.commits[1].commit.author = {"West", "w@x", 1700000000, -480};
  BlameColors colors = blame_colors(b, 10);
  ASSERT_EQ(colors.legend.size(), 2u);
  EXPECT_EQ(colors.legend[0].label, "a000000 2023-11-15 step 0 (1 face)");
  EXPECT_EQ(colors.legend[1].label, "a100000 2023-11-14 step 1 (1 face)");
  EXPECT_EQ(objects::format_date(b.commits[0].commit.author), "Wed Nov 15 00:13:20 2023 +0200");  // log's
}

}  // namespace
}  // namespace mvcs::vcs
