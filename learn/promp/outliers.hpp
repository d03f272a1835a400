#pragma once
// How far each demonstration lies from the others, after alignment (docs/promp.md, "Outliers"):
//   distance_i = RMS_t |p_i(t) - mean_{j != i} p_j(t)|  /  sqrt(mean_t tr S_{-i}(t) + floor^2),
// the demonstration's distance from the others' mean path in units of the others' own spread
// (S_{-i}(t): their sample covariance at t), pooled over the whole movement. A demonstration like
// the others scores about sqrt(1 + 1/(N - 1)) (its own spread plus the error of the others' mean);
// one more than kOutlierSpreads of the others' spreads away is an outlier: a rule from the
// definition, not fitted to recordings. The floor is of the order of a depth camera's noise on a
// wrist path at a metre (docs/promp.md, "Outliers"): demonstrations that all agree to within it are
// not told apart by it.
#include <vector>

#include "learn/promp/time_alignment.hpp"

namespace mimic {

inline constexpr double kOutlierSpreads = 3.0;
inline constexpr double kPathNoiseFloor = 0.005;  // metres

// One distance per demonstration; all zero for fewer than 3 (no spread of the others to measure by).
std::vector<double> outlier_distances(const AlignedDemos& aligned);

}  // namespace mimic
