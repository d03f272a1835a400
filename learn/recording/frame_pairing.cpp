#include "learn/recording/frame_pairing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mimic::recording {

std::optional<double> median_period(std::span<const double> stamps) {
  if (stamps.size() < 2) return std::nullopt;
  std::vector<double> d;
  for (std::size_t i = 1; i < stamps.size(); ++i) d.push_back(stamps[i] - stamps[i - 1]);
  std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
  const double p = d[d.size() / 2];
  return p > 0 && std::isfinite(p) ? std::optional(p) : std::nullopt;
}

double pairing_tolerance(std::optional<double> color_period, std::optional<double> depth_period) {
  const double longest = std::max(color_period.value_or(0), depth_period.value_or(0));
  return longest > 0 ? 0.5 * longest : 0.020;
}

Pairing pair_frames(std::span<const double> color, std::span<const double> depth, double tolerance) {
  Pairing p;
  p.depth_of.assign(color.size(), std::nullopt);
  if (depth.empty()) return p;
  std::size_t j = 0;
  for (std::size_t i = 0; i < color.size(); ++i) {
    while (j + 1 < depth.size() && std::abs(depth[j + 1] - color[i]) <= std::abs(depth[j] - color[i])) ++j;
    const double gap = std::abs(depth[j] - color[i]);
    if (p.nearest_gap < 0 || gap < p.nearest_gap) p.nearest_gap = gap;
    if (gap <= tolerance) p.depth_of[i] = j, ++p.paired;
  }
  return p;
}

std::string no_pairs_message(std::size_t color_frames, std::size_t depth_frames, double tolerance, double nearest_gap) {
  char buf[256];
  if (nearest_gap < 0)
    std::snprintf(buf, sizeof buf, "no colour frame has a depth frame (%zu colour, %zu depth frames)", color_frames, depth_frames);
  else
    std::snprintf(buf, sizeof buf,
                  "no colour frame has a depth frame within %.0f ms (%zu colour, %zu depth frames; the nearest pair is %.0f ms apart)",
                  tolerance * 1000, color_frames, depth_frames, nearest_gap * 1000);
  return buf;
}

}  // namespace mimic::recording
