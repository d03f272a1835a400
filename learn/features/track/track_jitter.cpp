#include "learn/features/track/track_jitter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mimic {

double wrist_jitter_mm(const HandTrack& t, const HandTrack& raw) {
  double sum = 0;
  std::size_t n = 0;
  for (std::size_t i = 1; i + 1 < t.samples.size() && i + 1 < raw.samples.size(); ++i) {
    if (!raw.samples[i - 1].valid || !raw.samples[i].valid || !raw.samples[i + 1].valid) continue;
    sum += (t.samples[i - 1].wrist - 2 * t.samples[i].wrist + t.samples[i + 1].wrist).squaredNorm();
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) * 1000 : 0;
}

std::vector<double> frame_turns_deg(const HandTrack& t) {
  std::vector<double> out(t.samples.size(), std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 1; i < t.samples.size(); ++i)
    if (t.samples[i - 1].valid && t.samples[i].valid)
      out[i] = angular_distance(t.samples[i - 1].hand, t.samples[i].hand) * 180 / std::numbers::pi;
  return out;
}

TurnStats turn_stats(const HandTrack& t) {
  std::vector<double> turns;
  for (double a : frame_turns_deg(t))
    if (std::isfinite(a)) turns.push_back(a);
  if (turns.empty()) return {};
  std::sort(turns.begin(), turns.end());
  const std::size_t n = turns.size();
  return {n % 2 ? turns[n / 2] : 0.5 * (turns[n / 2 - 1] + turns[n / 2]), turns.back()};
}

}  // namespace mimic
