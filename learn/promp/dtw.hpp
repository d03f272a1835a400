#pragma once
// Dynamic time warping of two sequences (docs/promp.md, "Time alignment"): the monotone, continuous
// pairing of their samples, both ends matched, of least summed cost. O(n m) time and memory; the
// demonstrations learned together are seconds long (a few hundred samples), so a band is not needed.
#include <functional>
#include <utility>
#include <vector>

namespace mimic {

struct WarpPath {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;  // (reference index, other index), in order
  double cost = 0;  // summed cost along the path
};

// `cost(i, j)`: the cost of pairing reference sample i with other sample j (>= 0).
WarpPath dynamic_time_warp(std::size_t n_reference, std::size_t n_other,
                           const std::function<double(std::size_t, std::size_t)>& cost);

}  // namespace mimic
