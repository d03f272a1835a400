#pragma once
// The measures of how a skill generalizes (issue "Defaults that work"), shared by tests/unit and
// bench/ so a figure in docs/ and a test's bound are the same number. All metres.
#include "core/demonstration.hpp"
#include "learn/dmp/skill_model.hpp"

namespace mimic::fixtures {

// A 2 s, 30 Hz loop: out 12 cm and back around a circle, ending 5 mm from its start.
Demonstration loop_demo();

struct Generalization {
  double goal_error_at_tau = 0;  // with continue_past_tau = false
  double duration_over_tau = 0;  // the default rollout's length / tau (tolerance, settling)
  double goal_distance = 0;      // what the default rollout leaves
  // The largest distance between the rollout's displacement from its start, mapped back by
  // `back`, and the demo's displacement from its start: 0 when the shape is kept exactly.
  double shape_error = 0;
  double extent = 0;  // the farthest the rollout gets from its start
};

// Rolls `model` out from `start` to `goal` at 1 kHz and compares with `demo`.
Generalization generalize(const SkillModel& model, const Demonstration& demo, const Vec3& start,
                          const Vec3& goal, const Mat3& back = Mat3::Identity());

}  // namespace mimic::fixtures
