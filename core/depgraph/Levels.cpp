#include "core/depgraph/Levels.h"

#include <algorithm>
#include <set>

namespace mvcs::core::depgraph {

std::vector<std::vector<uint32_t>> level(const Summary& s, size_t steps) {
  size_t n = s.deltas;
  std::vector<std::vector<uint32_t>> out;
  if (n == 0) return out;
  steps = std::clamp<size_t>(steps, 1, n);
  if (s.merges.size() + 1 < n) {
    // No merges recorded (a single delta): every delta is its own step.
    for (uint32_t i = 0; i < n; ++i) out.push_back({i});
    return out;
  }
  // Nodes made by the first n-steps merges exist at this level; later ones are split.
  size_t limit = n + (n - steps);
  auto leaves = [&](uint32_t node, std::vector<uint32_t>& into) {
    std::vector<uint32_t> stack{node};
    while (!stack.empty()) {
      uint32_t v = stack.back();
      stack.pop_back();
      if (v < n) {
        into.push_back(v);
        continue;
      }
      stack.push_back(s.merges[v - n].first);
      stack.push_back(s.merges[v - n].second);
    }
  };
  // In-order walk from the root: a split node is replaced by its two parts, first first.
  std::vector<uint32_t> stack{uint32_t(2 * n - 2)};
  while (!stack.empty()) {
    uint32_t v = stack.back();
    stack.pop_back();
    if (v < limit) {
      std::vector<uint32_t> step;
      leaves(v, step);
      std::sort(step.begin(), step.end());
      out.push_back(std::move(step));
      continue;
    }
    stack.push_back(s.merges[v - n].second);
    stack.push_back(s.merges[v - n].first);
  }
  return out;
}

std::vector<size_t> displayed_levels(size_t n) {
  std::set<size_t, std::greater<size_t>> levels;
  if (n == 0) return {};
  for (size_t k = n; k >= 1; k /= 2) levels.insert(k);
  for (size_t k = 2; k <= 20 && k <= n; ++k) levels.insert(k);
  for (size_t k = 21; k < 50 && k <= n; k += 2) levels.insert(k);
  return {levels.begin(), levels.end()};
}

}  // namespace mvcs::core::depgraph
