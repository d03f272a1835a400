#pragma once
// The paper's mean filter (eq. 9) made whole (docs/paper-fidelity.md):
// - odd k: the centred average of k samples;
// - even k: the centred "2 x k" average over k + 1 samples with half weight on the two ends, so
//   the output stays centred on the sample (a plain even window shifts it by half a sample);
// - ends: the signal is mirrored about each end (d c b a | a b c d ...), so every output sample
//   averages a full window. The ends, where a demonstration starts and stops, are smoothed like
//   the rest (the start and goal a DMP is learned from are not raw, noisy samples), and the
//   mirrored signal has zero slope there, as a demonstration at rest does.
// Angles must be unwrapped before filtering (unwrap_angles).
#include <algorithm>
#include <cstddef>
#include <span>

#include "core/hand_track.hpp"

namespace mimic {

// Calls visit(j, weight) for each input sample j that output sample i of an n-sample signal
// averages (weights sum to 1; j already mirrored into [0, n)).
template <class Visit>
void mean_filter_window(std::ptrdiff_t i, std::ptrdiff_t n, int k, Visit&& visit) {
  auto mirror = [n](std::ptrdiff_t j) {
    while (j < 0 || j >= n) j = j < 0 ? -j - 1 : 2 * n - j - 1;
    return j;
  };
  const std::ptrdiff_t half = k / 2;
  const double w = 1.0 / k;
  if (k % 2 == 0 && half > 0) {
    visit(mirror(i - half), 0.5 * w);
    for (std::ptrdiff_t j = i - half + 1; j <= i + half - 1; ++j) visit(mirror(j), w);
    visit(mirror(i + half), 0.5 * w);
  } else {
    for (std::ptrdiff_t j = i - half; j <= i + half; ++j) visit(mirror(j), w);
  }
}

void mean_filter(std::span<const double> in, std::span<double> out, int k);

// Filters a gap-free track: the wrist, the grasp measures and the orientation. For the palm
// feature (the default) the orientation is smoothed as rotations: each sample's the weighted mean
// rotation of its window (Euler angles derived from the result); for the paper's orientation
// feature the paper's way, its unwrapped Euler angles (its feature; quaternions recomputed).
// The grasp flag is left to the caller. Returns the track with filter_window = k.
HandTrack smooth_track(const HandTrack& track, int k);

// Mean filter of unit quaternions: each output the window's weighted mean rotation (the Karcher
// mean, found in the rotations' tangent space: no Euler singularities, no unwrapping).
inline constexpr int kKarcherSteps = 8;
void mean_filter_quaternions(std::span<const Quat> in, std::span<Quat> out, int k);

}  // namespace mimic
