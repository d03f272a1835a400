#include "learn/features/track_plausibility.hpp"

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

  // Speed: the longest chain of valid frames, each reachable from its predecessor.
  std::vector<std::size_t> idx;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i].valid) idx.push_back(i);
  const std::size_t n = idx.size();
  if (n < 2) return report;
  std::vector<int> length(n, 1);
  std::vector<long> prev(n, -1);
  for (std::size_t b = 0; b < n; ++b) {
    const HandSample& sb = v[idx[b]];
    for (std::size_t a = b; a-- > 0;) {
      const HandSample& sa = v[idx[a]];
      const double dt = sb.t - sa.t;
      // Far enough back to step over a burst of wrong frames longer than max_gap (the gap check
      // then reports the hand lost) without searching the whole track from every frame.
      if (dt > kLookback * std::max(o.max_gap, 0.5) && a + 1 < b) break;
      if ((sb.wrist - sa.wrist).norm() > o.max_speed * dt) continue;
      if (length[a] + 1 > length[b]) length[b] = length[a] + 1, prev[b] = static_cast<long>(a);
    }
  }
  std::size_t end = 0;
  for (std::size_t b = 1; b < n; ++b)
    if (length[b] > length[end]) end = b;
  std::vector<bool> keep(n, false);
  for (long k = static_cast<long>(end); k >= 0; k = prev[static_cast<std::size_t>(k)]) keep[static_cast<std::size_t>(k)] = true;
  for (std::size_t k = 0; k < n; ++k)
    if (!keep[k]) make_gap(v[idx[k]], GapReason::too_fast), ++report.too_fast;
  return report;
}

}  // namespace mimic
