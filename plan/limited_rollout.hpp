#pragma once
// A skill's trajectory as a robot accepts it: the DMP rollout of a request, made within the
// robot's limits by robot/limited_trajectory.hpp (time-scaled where it would break one, or
// refused), the default of every face (docs/robot.md#trajectories-within-limits). limits=none
// gives the raw rollout, for robots Mimic does not describe.
#include <optional>
#include <string>

#include "learn/dmp/rollout.hpp"
#include "learn/dmp/skill_model.hpp"
#include "robot/limited_trajectory.hpp"

namespace mimic::plan {

struct PlanOptions {
  bool limits = true;  // false: limits=none, the raw rollout
  robot::LimitOptions check;
};

// The values of the query parameters limits (the robot's name or none) and time_scaling
// (on or off), as every face names them; throws InputError naming the parameter.
PlanOptions plan_options(const std::optional<std::string>& limits, const std::optional<std::string>& time_scaling,
                         const robot::Robot& robot);

struct PlannedTrajectory {
  robot::LimitedTrajectory limited;  // trajectory, feasibility, scale, the arm's start
  double requested_duration = 0;     // s: the request's (or the demo's)
  bool limits_applied = true;
};

PlannedTrajectory plan_trajectory(const SkillModel& model, const RolloutRequest& request, const robot::Robot& robot,
                                  const PlanOptions& options);

}  // namespace mimic::plan
