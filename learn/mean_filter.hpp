#pragma once
// The paper's mean filter (eq. 8) made whole (paper-notes.md item 7):
// - odd k: the centred average of k samples;
// - even k: the centred "2 x k" average over k + 1 samples with half weight on the two ends, so
//   the output stays centred on the sample (a plain even window shifts it by half a sample);
// - ends: the window shrinks symmetrically (to 2h + 1 samples, h the distance to the nearer end),
//   so the ends stay centred too and a straight line passes through unchanged.
// Angles must be unwrapped before filtering (unwrap_angles).
#include <algorithm>
#include <cstddef>
#include <span>

#include "core/hand_track.hpp"

namespace mimic {

// Calls visit(j, weight) for each input sample j that output sample i of an n-sample signal
// averages (weights sum to 1).
template <class Visit>
void mean_filter_window(std::ptrdiff_t i, std::ptrdiff_t n, int k, Visit&& visit) {
  const std::ptrdiff_t half = k / 2;
  const std::ptrdiff_t h = std::min({half, i, n - 1 - i});
  if (h == half && k % 2 == 0 && h > 0) {
    const double w = 1.0 / k;
    visit(i - h, 0.5 * w);
    for (std::ptrdiff_t j = i - h + 1; j <= i + h - 1; ++j) visit(j, w);
    visit(i + h, 0.5 * w);
  } else {
    const double w = 1.0 / static_cast<double>(2 * h + 1);
    for (std::ptrdiff_t j = i - h; j <= i + h; ++j) visit(j, w);
  }
}

void mean_filter(std::span<const double> in, std::span<double> out, int k);

// Filters a gap-free track: the wrist, the thumb-index distance and the orientation. For the
// paper's orientation feature that is the paper's way, the unwrapped Euler angles (quaternions
// recomputed from them); for the palm feature, whose Euler angles pass through gimbal lock, each
// quaternion is averaged in its own tangent space (Euler angles derived from the result).
// The grasp flag is left to the caller. Returns the track with filter_window = k.
HandTrack smooth_track(const HandTrack& track, int k);

// Mean filter of unit quaternions in the tangent space of each sample (no Euler singularities).
void mean_filter_quaternions(std::span<const Quat> in, std::span<Quat> out, int k);

}  // namespace mimic
