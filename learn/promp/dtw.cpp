#include "learn/promp/dtw.hpp"

#include <algorithm>
#include <limits>

namespace mimic {

WarpPath dynamic_time_warp(std::size_t n, std::size_t m,
                           const std::function<double(std::size_t, std::size_t)>& cost) {
  WarpPath out;
  if (n == 0 || m == 0) return out;
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<double> acc(n * m, inf);
  auto at = [&](std::size_t i, std::size_t j) -> double& { return acc[i * m + j]; };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < m; ++j) {
      const double c = cost(i, j);
      if (i == 0 && j == 0) {
        at(i, j) = c;
        continue;
      }
      double best = inf;
      if (i > 0 && j > 0) best = at(i - 1, j - 1);
      if (i > 0) best = std::min(best, at(i - 1, j));
      if (j > 0) best = std::min(best, at(i, j - 1));
      at(i, j) = c + best;
    }
  out.cost = at(n - 1, m - 1);
  // Back from the end, preferring the diagonal on ties (no needless stalls).
  std::size_t i = n - 1, j = m - 1;
  out.pairs.emplace_back(i, j);
  while (i > 0 || j > 0) {
    if (i == 0) --j;
    else if (j == 0) --i;
    else {
      const double d = at(i - 1, j - 1), up = at(i - 1, j), left = at(i, j - 1);
      if (d <= up && d <= left) --i, --j;
      else if (up < left) --i;
      else --j;
    }
    out.pairs.emplace_back(i, j);
  }
  std::reverse(out.pairs.begin(), out.pairs.end());
  return out;
}

}  // namespace mimic
