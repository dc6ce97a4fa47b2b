#include "core/matching/MinCostAssignment.h"

#include <limits>

namespace mvcs::core::matching {

std::vector<size_t> min_cost_assignment(const std::vector<double>& cost, size_t rows, size_t cols) {
  // Potentials u (rows) and v (columns), 1-based with column 0 as the free end of each
  // augmenting path (e-maxx's form of the Kuhn-Munkres method).
  const double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> u(rows + 1, 0), v(cols + 1, 0);
  std::vector<size_t> owner(cols + 1, 0), way(cols + 1, 0);
  for (size_t i = 1; i <= rows; ++i) {
    owner[0] = i;
    size_t j0 = 0;
    std::vector<double> least(cols + 1, kInf);
    std::vector<char> used(cols + 1, 0);
    do {
      used[j0] = 1;
      const size_t i0 = owner[j0];
      double delta = kInf;
      size_t j1 = 0;
      for (size_t j = 1; j <= cols; ++j) {
        if (used[j]) continue;
        const double reduced = cost[(i0 - 1) * cols + (j - 1)] - u[i0] - v[j];
        if (reduced < least[j]) least[j] = reduced, way[j] = j0;
        if (least[j] < delta) delta = least[j], j1 = j;
      }
      for (size_t j = 0; j <= cols; ++j) {
        if (used[j]) u[owner[j]] += delta, v[j] -= delta;
        else least[j] -= delta;
      }
      j0 = j1;
    } while (owner[j0] != 0);
    do {
      const size_t j1 = way[j0];
      owner[j0] = owner[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  std::vector<size_t> column(rows, 0);
  for (size_t j = 1; j <= cols; ++j)
    if (owner[j] != 0) column[owner[j] - 1] = j - 1;
  return column;
}

}  // namespace mvcs::core::matching
