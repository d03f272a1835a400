#include "learn/features/track/track_plausibility.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mimic {
namespace {

void make_gap(HandSample& s, GapReason why) {
  const double t = s.t;
  s = HandSample{};
  s.t = t;
  s.gap = why;
}

}  // namespace

bool hand_shaped(const HandJoints& p) {
  const double index = (p[5] - p[0]).norm(), pinky = (p[17] - p[0]).norm(), pinch = (p[4] - p[8]).norm();
  return index >= kKnuckleMin && index <= kKnuckleMax && pinky >= kKnuckleMin && pinky <= kKnuckleMax &&
         pinch <= kThumbIndexMax;
}

PlausibilityReport reject_implausible(HandTrack& track, const PlausibilityOptions& o) {
  PlausibilityReport report;
  auto& v = track.samples;

  // Shape: joint distances, and the scale against the demonstration's median.
  std::vector<double> scales;
  for (const HandSample& s : v)
    if (s.valid) scales.push_back(s.hand_scale);
  if (!scales.empty()) {
    std::nth_element(scales.begin(), scales.begin() + static_cast<long>(scales.size() / 2), scales.end());
    const double median = scales[scales.size() / 2];
    for (HandSample& s : v) {
      if (!s.valid) continue;
      const bool shaped = (!s.landmarks || hand_shaped(*s.landmarks)) &&
                          std::abs(s.hand_scale / median - 1) <= o.scale_tolerance;
      if (!shaped) make_gap(s, GapReason::not_hand_shaped), ++report.not_hand_shaped;
    }
  }

  const double lookback = kLookback * std::max(o.max_gap, 0.5);
  auto valid_indices = [&v] {
    std::vector<std::size_t> idx;
    for (std::size_t i = 0; i < v.size(); ++i)
      if (v[i].valid) idx.push_back(i);
    return idx;
  };
  // Speed: the longest chain of valid frames, each reachable from its predecessor.
  std::vector<std::size_t> idx = valid_indices();
  if (idx.size() < 2) return report;
  std::vector<bool> keep = longest_reachable_chain(track, idx, lookback, [&](const HandSample& a, const HandSample& b) {
    return (b.wrist - a.wrist).norm() <= o.max_speed * (b.t - a.t);
  });
  for (std::size_t k = 0; k < idx.size(); ++k)
    if (!keep[k]) make_gap(v[idx[k]], GapReason::too_fast), ++report.too_fast;

  // Turning: among the frames kept, the longest chain whose hand turns no faster than a hand can.
  idx = valid_indices();
  keep = longest_reachable_chain(track, idx, lookback, [&](const HandSample& a, const HandSample& b) {
    return angular_distance(a.hand, b.hand) <= o.max_angular_speed * (b.t - a.t);
  });
  for (std::size_t k = 0; k < idx.size(); ++k)
    if (!keep[k]) v[idx[k]].orientation_interpolated = true, ++report.turned_too_fast;
  return report;
}

}  // namespace mimic
