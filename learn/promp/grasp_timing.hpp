#pragma once
// The grasp schedule of several aligned demonstrations (docs/promp.md, "Grasp"): each one's closes
// and releases, at the halfway time between the samples where its grip changes, carried onto the
// common clock by its warp; the schedule most demonstrations share (initial state and number of
// changes) is learned as the median time of each change, with its spread.
#include <vector>

#include "core/demonstration.hpp"
#include "learn/promp/time_alignment.hpp"

namespace mimic {

struct GraspChange {
  double t = 0;          // seconds on the common clock: the median over the demonstrations
  double value = 0;      // 1 closes, 0 opens
  double spread = 0;     // seconds: the sample standard deviation of the demonstrations' times (0 for one)
};

struct GraspTiming {
  double initial = 0;
  std::vector<GraspChange> changes;
  std::vector<std::size_t> differing;  // demonstrations whose schedule is another (not in the medians)
};

// `demos`: as recorded (the times of `aligned` refer to them).
GraspTiming grasp_timing(const std::vector<Demonstration>& demos, const AlignedDemos& aligned);

}  // namespace mimic
