// Minimum-cost assignment of rows to columns (the Hungarian method).
#pragma once

#include <cstddef>
#include <vector>

namespace mvcs::core::matching {

// Each of `rows` rows gets a distinct column of `cols` (rows <= cols) so that the sum of
// the chosen costs is least. `cost` is row-major, rows x cols, finite. Returns each row's
// column. O(rows^2 cols) time, O(rows + cols) extra memory; pure.
std::vector<size_t> min_cost_assignment(const std::vector<double>& cost, size_t rows, size_t cols);

}  // namespace mvcs::core::matching
