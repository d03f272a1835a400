#include "learn/promp/outliers.hpp"

#include <cmath>

namespace mimic {

std::vector<double> outlier_distances(const AlignedDemos& aligned) {
  const std::size_t n = aligned.demos.size(), samples = aligned.t.size();
  std::vector<double> out(n, 0);
  if (n < 3) return out;
  for (std::size_t i = 0; i < n; ++i) {
    double distance2 = 0, spread2 = 0;
    for (std::size_t k = 0; k < samples; ++k) {
      Vec3 mean = Vec3::Zero();
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) mean += aligned.demos[j].position[k];
      mean /= static_cast<double>(n - 1);
      double trace = 0;
      for (std::size_t j = 0; j < n; ++j)
        if (j != i) trace += (aligned.demos[j].position[k] - mean).squaredNorm();
      spread2 += trace / static_cast<double>(n - 2);
      distance2 += (aligned.demos[i].position[k] - mean).squaredNorm();
    }
    const double count = static_cast<double>(samples);
    out[i] = std::sqrt(distance2 / count) / std::sqrt(spread2 / count + kPathNoiseFloor * kPathNoiseFloor);
  }
  return out;
}

}  // namespace mimic
