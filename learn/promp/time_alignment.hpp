#pragma once
// Time alignment of several demonstrations of one task (docs/promp.md, "Time alignment").
//
// Each demonstration is warped onto a reference (the one of median duration) by dynamic time
// warping on position, orientation and grasp together: a pair of samples costs
//   sqrt(|p - p'|^2 + (metres_per_radian angle(q, q'))^2 + (metres_per_grip (g - g'))^2),
// metres throughout. The warp (the demo's own time at each reference sample) is smoothed and made
// strictly increasing; the common clock is the mean over the demonstrations of the time each
// reaches a reference sample, so the learned movement runs at the demonstrations' mean pace.
#include <span>
#include <vector>

#include "core/demonstration.hpp"

namespace mimic {

struct AlignmentOptions {
  // A turn of one radian weighs as a path 10 cm apart: the fingertips of the Panda's gripper are
  // about 10 cm from its flange, so that is how far they move (docs/promp.md).
  double metres_per_radian = 0.1;
  // A grasp state unlike the reference's weighs as 10 cm of path: closing and opening are the
  // task's events, to be paired before any detail of the path.
  double metres_per_grip = 0.1;
  // Seconds of the reference: the warp's moving average (DTW pairs stall and jump by whole samples).
  double warp_smoothing = 0.1;
};

struct AlignedDemos {
  std::vector<double> t;              // the common clock, from 0, strictly increasing
  std::vector<Demonstration> demos;   // each resampled at its warp, on the common clock t
  // Per demo, its own time (seconds from its first sample) at each sample of the common clock.
  std::vector<std::vector<double>> source_time;
  std::vector<double> cost;  // per demo: mean pair cost along its warp path (metres); 0 for the reference
  std::size_t reference = 0;
};

// At least two demonstrations, each valid (learn/dmp/fit.hpp validate_demonstration). Throws
// InputError naming "demos".
AlignedDemos align_demonstrations(std::span<const Demonstration> demos, const AlignmentOptions& options = {});

// One demonstration warped onto a reference (each valid): its own time at each reference sample and
// the mean pair cost of the warp path (metres). What align_demonstrations does for each demo.
struct Warp {
  std::vector<double> source_time;
  double cost = 0;
};
Warp warp_onto(const Demonstration& reference, const Demonstration& other, const AlignmentOptions& options = {});

// A demonstration sampled at times `at` (seconds from its first sample, within its duration):
// positions and grip interpolated linearly, orientations by slerp. Its times are `clock`.
Demonstration resample(const Demonstration& demo, std::span<const double> at, std::span<const double> clock);

// The common-clock time at which demo `index` of `aligned` is at its own time `source_t` (the
// inverse of its warp, linear between samples, clamped to the ends).
double common_time(const AlignedDemos& aligned, std::size_t index, double source_t);

}  // namespace mimic
