#include "core/crosscomp/Isomap.h"

#include <Eigen/Dense>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <queue>
#include <thread>

namespace mvcs::core::crosscomp {
namespace {

using Edge = std::pair<size_t, double>;  // neighbour, length

std::vector<std::vector<Edge>> neighbourhood(const std::vector<double>& d, const std::vector<size_t>& group,
                                             size_t k) {
  const size_t n = group.size();
  const size_t groups = n ? *std::max_element(group.begin(), group.end()) + 1 : 0;
  std::vector<std::vector<size_t>> near(n);
  std::vector<size_t> order;
  for (size_t i = 0; i < n; ++i) {
    order.clear();
    for (size_t j = 0; j < n; ++j)
      if (j != i) order.push_back(j);
    auto closer = [&](size_t a, size_t b) { return d[i * n + a] != d[i * n + b] ? d[i * n + a] < d[i * n + b] : a < b; };
    size_t take = std::min(k, order.size());
    std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(take), order.end(), closer);
    near[i].assign(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(take));
    std::vector<size_t> best(groups, n);
    for (size_t j : order)
      if (group[j] != group[i] && (best[group[j]] == n || closer(j, best[group[j]]))) best[group[j]] = j;
    for (size_t b : best)
      if (b != n) near[i].push_back(b);
  }
  std::vector<std::vector<Edge>> g(n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j : near[i]) {
      g[i].emplace_back(j, d[i * n + j]);
      g[j].emplace_back(i, d[i * n + j]);
    }
  for (auto& e : g) {
    std::sort(e.begin(), e.end());
    e.erase(std::unique(e.begin(), e.end()), e.end());
  }
  return g;
}

void shortest_paths(const std::vector<std::vector<Edge>>& g, size_t from, double* out) {
  const size_t n = g.size();
  std::fill(out, out + n, std::numeric_limits<double>::infinity());
  using Item = std::pair<double, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  out[from] = 0;
  q.emplace(0, from);
  while (!q.empty()) {
    auto [dist, v] = q.top();
    q.pop();
    if (dist > out[v]) continue;
    for (auto [w, len] : g[v])
      if (dist + len < out[w]) {
        out[w] = dist + len;
        q.emplace(out[w], w);
      }
  }
}

}  // namespace

std::vector<std::array<double, 3>> isomap(const std::vector<double>& d, const std::vector<size_t>& group,
                                          const IsomapOptions& o) {
  const size_t n = group.size();
  std::vector<std::array<double, 3>> out(n, {0, 0, 0});
  if (n < 2) return out;
  auto g = neighbourhood(d, group, o.k);
  std::vector<double> geo(n * n);
  std::atomic<size_t> next{0};
  auto work = [&] {
    for (size_t i; (i = next.fetch_add(1)) < n;) shortest_paths(g, i, geo.data() + i * n);
  };
  {
    std::vector<std::jthread> pool;
    for (unsigned t = 1; t < std::max(1u, o.threads); ++t) pool.emplace_back(work);
    work();
  }
  double largest = 0;
  for (double x : geo)
    if (std::isfinite(x)) largest = std::max(largest, x);
  Eigen::MatrixXd b(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i)
    for (size_t j = 0; j < n; ++j) {
      // Symmetric by construction of the graph; the mean guards round-off of path sums.
      double x = 0.5 * (geo[i * n + j] + geo[j * n + i]);
      if (!std::isfinite(x)) x = largest;
      b(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = -0.5 * x * x;
    }
  Eigen::VectorXd row_mean = b.rowwise().mean();
  double mean = row_mean.mean();
  b.rowwise() -= row_mean.transpose();
  b.colwise() -= row_mean;
  b.array() += mean;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(b);
  const auto& values = eig.eigenvalues();  // ascending
  for (int axis = 0; axis < 3 && axis < static_cast<int>(n); ++axis) {
    Eigen::Index c = static_cast<Eigen::Index>(n) - 1 - axis;
    if (!(values(c) > 0)) continue;
    double s = std::sqrt(values(c));
    auto v = eig.eigenvectors().col(c);
    // A fixed sign (the largest component positive), so that results repeat.
    Eigen::Index at = 0;
    v.cwiseAbs().maxCoeff(&at);
    double sign = v(at) < 0 ? -1 : 1;
    for (size_t i = 0; i < n; ++i) out[i][static_cast<size_t>(axis)] = sign * s * v(static_cast<Eigen::Index>(i));
  }
  return out;
}

}  // namespace mvcs::core::crosscomp
