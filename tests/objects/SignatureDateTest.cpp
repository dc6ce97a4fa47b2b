// Dates print in the signer's own zone, git's default and short forms.
#include <gtest/gtest.h>

#include "objects/SignatureDate.h"

namespace mvcs::objects {
namespace {

// 1700000000 is Tue Nov 14 22:13:20 2023 UTC.
TEST(SignatureDate, InTheSignersZone) {
  EXPECT_EQ(format_date({"a", "a@x", 1700000000, 0}), "Tue Nov 14 22:13:20 2023 +0000");
  EXPECT_EQ(format_date({"a", "a@x", 1700000000, 120}), "Wed Nov 15 00:13:20 2023 +0200");
  EXPECT_EQ(format_date({"a", "a@x", 1700000000, -570}), "Tue Nov 14 12:43:20 2023 -0930");
  EXPECT_EQ(format_short_date({"a", "a@x", 1700000000, 0}), "2023-11-14");
  EXPECT_EQ(format_short_date({"a", "a@x", 1700000000, 120}), "2023-11-15");
  EXPECT_EQ(format_short_date({"a", "a@x", 1699999999 - 22 * 3600, -60}), "2023-11-13");
  // git pads no day: "Dec 2", not "Dec  2".
  EXPECT_EQ(format_date({"a", "a@x", 1701475200, 0}), "Sat Dec 2 00:00:00 2023 +0000");
}

}  // namespace
}  // namespace mvcs::objects
