// core/matching/MinCostAssignment.h against every assignment of small random matrices.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>

#include "core/matching/MinCostAssignment.h"

namespace mvcs::core::matching {
namespace {

// The least total over every injective map of rows to columns (rows <= cols <= 7).
double brute_force(const std::vector<double>& cost, size_t rows, size_t cols) {
  std::vector<size_t> perm(cols);
  std::iota(perm.begin(), perm.end(), 0);
  double best = INFINITY;
  do {
    double total = 0;
    for (size_t r = 0; r < rows; ++r) total += cost[r * cols + perm[r]];
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

TEST(MinCostAssignment, FindsTheLeastTotalOfEveryAssignment) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const size_t cols = 1 + rng() % 7, rows = 1 + rng() % cols;
    std::vector<double> cost(rows * cols);
    for (double& c : cost) c = trial % 3 == 0 ? double(rng() % 4) : std::uniform_real_distribution<double>(0, 10)(rng);
    std::vector<size_t> column = min_cost_assignment(cost, rows, cols);
    ASSERT_EQ(column.size(), rows);
    std::set<size_t> distinct(column.begin(), column.end());
    EXPECT_EQ(distinct.size(), rows) << "each row its own column";
    double total = 0;
    for (size_t r = 0; r < rows; ++r) {
      ASSERT_LT(column[r], cols);
      total += cost[r * cols + column[r]];
    }
    EXPECT_NEAR(total, brute_force(cost, rows, cols), 1e-9) << rows << "x" << cols << " trial " << trial;
  }
}

TEST(MinCostAssignment, TheGreedyChoiceIsNotTaken) {
  // Row 0's cheapest column is the only one row 1 can afford.
  const std::vector<double> cost = {1, 2,  //
                                    1, 100};
  EXPECT_EQ(min_cost_assignment(cost, 2, 2), (std::vector<size_t>{1, 0}));
}

}  // namespace
}  // namespace mvcs::core::matching
