#include "core/layout/WritePlan.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

namespace mvcs::core::layout {
namespace {

void put_records(OutputBuffer& out, uint8_t kind, uint32_t first, uint32_t end) {
  for (uint32_t i = first; i < end; ++i) {
    out.put(char('a' + kind));
    out.put_uint(i);
    out.put('\n');
  }
}

// Whatever the plan and wherever the split falls (inside a run, on a text piece, at
// either end), write() gives the bytes of one pass in order, split or not.
TEST(WritePlan, WritesThePiecesInOrderWhereverTheSplitFalls) {
  std::mt19937 rng(5);
  std::vector<std::string> texts;
  for (int i = 0; i < 50; ++i) texts.push_back("# text " + std::to_string(i) + "\n");
  for (int round = 0; round < 300; ++round) {
    WritePlan plan;
    std::string expected;
    uint32_t next[3] = {0, 0, 0};
    const int pieces = 1 + int(rng() % 12);
    for (int p = 0; p < pieces; ++p) {
      if (rng() % 3 == 0) {
        const std::string& t = texts[rng() % texts.size()];
        if (rng() % 2) plan.text(t);
        else plan.owned_text(std::string(t));
        expected += t;
        continue;
      }
      const uint8_t kind = uint8_t(rng() % 3);
      for (uint32_t n = rng() % 40; n > 0; --n) {
        plan.record(kind, next[kind]);
        expected += char('a' + kind) + std::to_string(next[kind]++) + "\n";
      }
    }
    // Work inflated so that every plan takes the two-thread path, with uneven weights.
    const size_t per_record = rng() % 2 ? 1 << 16 : 1 << 14;
    auto estimate = [&](uint8_t kind, uint32_t first, uint32_t end) {
      return WritePlan::RunSize{size_t(end - first) * 6, size_t(end - first) * per_record * (kind + 1)};
    };
    ASSERT_EQ(plan.write(put_records, estimate, false), expected) << "round " << round;
    auto small = [](uint8_t, uint32_t first, uint32_t end) { return WritePlan::RunSize{end - first, end - first}; };
    ASSERT_EQ(plan.write(put_records, small, true), expected) << "round " << round;
  }
  EXPECT_EQ(WritePlan().write(put_records, [](uint8_t, uint32_t, uint32_t) { return WritePlan::RunSize{}; }, false),
            "");
}

// An error in either half reaches the caller, after both threads have stopped.
TEST(WritePlan, AnErrorInEitherHalfReachesTheCaller) {
  for (uint32_t bad : {3u, 997u}) {
    WritePlan plan;
    for (uint32_t i = 0; i < 1000; ++i) plan.record(0, i);
    auto put = [bad](OutputBuffer& out, uint8_t kind, uint32_t first, uint32_t end) {
      if (first <= bad && bad < end) throw std::invalid_argument("record " + std::to_string(bad));
      put_records(out, kind, first, end);
    };
    auto estimate = [](uint8_t, uint32_t first, uint32_t end) {
      return WritePlan::RunSize{end - first, size_t(end - first) << 12};
    };
    EXPECT_THROW(plan.write(put, estimate, false), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace mvcs::core::layout
