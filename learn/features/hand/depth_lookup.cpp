#include "learn/features/hand/depth_lookup.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace mimic {

std::optional<double> robust_depth(const DepthImageView& img, double x, double y,
                                   const DepthLookupOptions& o) {
  if (!std::isfinite(x) || !std::isfinite(y)) return std::nullopt;
  const int px = static_cast<int>(std::floor(x)), py = static_cast<int>(std::floor(y));
  if (px < 0 || py < 0 || px >= img.width || py >= img.height) return std::nullopt;
  constexpr int kLargest = 31;
  std::array<std::uint16_t, kLargest * kLargest> buf;
  const int max_window = std::min(o.max_window, kLargest);
  for (int w = std::max(1, o.initial_window); w <= max_window; w += 2) {
    const int r = w / 2;
    const int x0 = std::max(0, px - r), x1 = std::min(img.width - 1, px + r);
    const int y0 = std::max(0, py - r), y1 = std::min(img.height - 1, py + r);
    std::size_t n = 0;
    for (int yy = y0; yy <= y1; ++yy)
      for (int xx = x0; xx <= x1; ++xx)
        if (const std::uint16_t v = img.at(xx, yy); v != 0) buf[n++] = v;
    const int in_image = (x1 - x0 + 1) * (y1 - y0 + 1);
    if (n == 0 || static_cast<double>(n) < o.min_valid_share * in_image) continue;
    const auto k = static_cast<std::size_t>(
        std::clamp(std::lround(o.percentile * static_cast<double>(n - 1)), 0L,
                   static_cast<long>(n - 1)));
    std::nth_element(buf.begin(), buf.begin() + static_cast<long>(k), buf.begin() + static_cast<long>(n));
    return buf[k] * img.metres_per_unit;
  }
  return std::nullopt;
}

}  // namespace mimic
