#include "core/people/hungarian.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/util/error.h"

namespace hribench::people {

std::vector<int> SolveAssignment(const std::vector<std::vector<double>>& cost) {
  const int rows = static_cast<int>(cost.size());
  if (rows == 0) return {};
  const int cols = static_cast<int>(cost[0].size());
  for (const auto& r : cost) HRIBENCH_CHECK_MSG(static_cast<int>(r.size()) == cols, "ragged cost");
  std::vector<int> result(rows, -1);
  if (cols == 0) return result;
  // Forbidden pairs get a cost larger than any sum of allowed ones, so the optimum uses as few of
  // them as possible (= as many allowed pairs as possible); they are dropped afterwards.
  double max_abs = 0.0;
  for (const auto& r : cost)
    for (double c : r)
      if (std::isfinite(c)) max_abs = std::max(max_abs, std::abs(c));
  const double big = (max_abs + 1.0) * (std::min(rows, cols) + 1) * 2.0;
  // The algorithm below needs rows <= cols; transpose otherwise.
  const bool transpose = rows > cols;
  const int n = transpose ? cols : rows;
  const int m = transpose ? rows : cols;
  const auto a = [&](int i, int j) {  // 1-based i in [1, n], j in [1, m]
    const double c = transpose ? cost[j - 1][i - 1] : cost[i - 1][j - 1];
    return std::isfinite(c) ? c : big;
  };
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0.0), v(m + 1, 0.0);
  std::vector<int> p(m + 1, 0), way(m + 1, 0);
  for (int i = 1; i <= n; ++i) {
    p[0] = i;
    int j0 = 0;
    std::vector<double> minv(m + 1, inf);
    std::vector<char> used(m + 1, 0);
    do {
      used[j0] = 1;
      const int i0 = p[j0];
      double delta = inf;
      int j1 = 0;
      for (int j = 1; j <= m; ++j) {
        if (used[j]) continue;
        const double cur = a(i0, j) - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (int j = 0; j <= m; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const int j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (int j = 1; j <= m; ++j) {
    if (p[j] == 0) continue;
    const int r = transpose ? j - 1 : p[j] - 1;
    const int c = transpose ? p[j] - 1 : j - 1;
    if (std::isfinite(cost[r][c])) result[r] = c;
  }
  return result;
}

}  // namespace hribench::people
