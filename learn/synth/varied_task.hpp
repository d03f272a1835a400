#pragma once
// Several demonstrations of one task with known variation (docs/promp.md, "Synthesized sets"), as
// trajectories: a reach, grasp, carry and place whose every demonstration differs from the task's
// own path by what a person's repetitions differ by, each known exactly:
//   - where it starts: an offset that fades out over the movement (minimum jerk);
//   - its speed: its own duration, and a pace that is uneven along the way
//     (phase u at time t: t / duration = u + a sin(2 pi u) / (2 pi), |a| < 1);
//   - a deviation at mid-path: `deviation` metres sideways (horizontal, across the start->goal
//     direction: along the path it would be a change of pace), a Gaussian bump at u = 0.5.
// The grasp closes at u = close_u and opens at u = release_u in every one.
#include <vector>

#include "core/demonstration.hpp"

namespace mimic::synth {

struct TaskVariation {
  Vec3 start_offset = Vec3::Zero();  // metres
  double duration = 4;               // seconds
  double pace = 0;                   // a: the uneven pace
  double deviation = 0;              // metres at mid-path, sideways
  bool corrupted = false;            // another path altogether: over a 15 cm higher arc, wide to the side
};

struct VariedTask {
  double fps = 30;
  double close_u = 0.3, release_u = 0.7;
  std::vector<TaskVariation> variations;

  // The i-th demonstration's true position and orientation at phase u, and its time at phase u.
  Vec3 position(std::size_t i, double u) const;
  Quat orientation(std::size_t i, double u) const;
  double time_at(std::size_t i, double u) const;
  // The demonstration sampled at fps, from t = 0 to its duration.
  Demonstration demonstration(std::size_t i) const;
  std::vector<Demonstration> demonstrations() const;
};

// Five demonstrations: starts within 2 cm, durations 3.6 to 4.4 s, paces -0.3 to 0.3, deviations
// of -2, -1, 0, +1, +2 cm at mid-path. `with_corrupted`: a sixth on another path.
VariedTask five_demo_task(bool with_corrupted = false);

}  // namespace mimic::synth
