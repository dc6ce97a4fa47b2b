#include "core/ElementValues.h"

#include <cstring>

namespace mvcs::core {

bool same_bits(const double* a, const double* b, size_t n) { return n == 0 || std::memcmp(a, b, n * sizeof(double)) == 0; }

bool same_column_values(const std::vector<Column>& a, size_t i, const std::vector<Column>& b, size_t j) {
  if (a.size() != b.size()) return false;
  for (size_t k = 0; k < a.size(); ++k) {
    const Column &x = a[k], &y = b[k];
    if (x.is_list != y.is_list) return false;
    if (!x.is_list) {
      if (!same_bits(&x.values[i], &y.values[j], 1)) return false;
      continue;
    }
    const uint32_t n = x.offsets[i + 1] - x.offsets[i];
    if (n != y.offsets[j + 1] - y.offsets[j] || !same_bits(x.values.data() + x.offsets[i], y.values.data() + y.offsets[j], n))
      return false;
  }
  return true;
}

bool same_vertex_values(const Mesh& a, size_t va, const Mesh& b, size_t vb) {
  return same_bits(&a.positions[3 * va], &b.positions[3 * vb], 3) &&
         same_column_values(a.vertex_columns, va, b.vertex_columns, vb);
}

}  // namespace mvcs::core
