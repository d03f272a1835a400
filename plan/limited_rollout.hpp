#pragma once
// A skill's trajectory as a robot accepts it: the DMP rollout of a request, made within the
// robot's limits by robot/limited_trajectory.hpp (time-scaled where it would break one, or
// refused), the default of every face (docs/robot.md#trajectories-within-limits). limits=none
// gives the raw rollout, for robots Mimic does not describe.
#include <optional>
#include <string>

#include "learn/dmp/rollout.hpp"
#include "learn/dmp/skill_model.hpp"
#include "plan/obstacle_plan.hpp"
#include "robot/limited_trajectory.hpp"

namespace mimic::plan {

struct PlanOptions {
  bool limits = true;  // false: limits=none, the raw rollout
  robot::LimitOptions check;
  ObstacleOptions obstacles;  // none: the plain rollout (plan/obstacle_plan.hpp)
};

// The values of the query parameters limits (the robot's name or none) and time_scaling
// (on or off), as every face names them; throws InputError naming the parameter.
PlanOptions plan_options(const std::optional<std::string>& limits, const std::optional<std::string>& time_scaling,
                         const robot::Robot& robot);

struct PlannedTrajectory {
  robot::LimitedTrajectory limited;  // trajectory, feasibility, scale, the arm's start
  double requested_duration = 0;     // s: the request's (or the demo's)
  bool limits_applied = true;
  std::optional<AvoidanceOutcome> avoidance;  // with obstacles: their clearances
};

PlannedTrajectory plan_trajectory(const SkillModel& model, const RolloutRequest& request, const robot::Robot& robot,
                                  const PlanOptions& options);

// What planning decided for a request, without the trajectory: enough to make the same
// trajectory again with one rollout (no inverse kinematics, no limit check), since planning is
// deterministic. A server keeps these for requests it has planned (server/routes/trajectory.cpp).
struct PlanOutcome {
  PlannedTrajectory planned;  // its limited.trajectory left empty
  std::optional<std::string> refused_field, refused_message;  // a refusal (robot::LimitError)
  bool unreachable = false;
};
PlanOutcome outcome_of(const PlannedTrajectory& planned);
// The trajectory of a known outcome: the rollout at its factor, eased as planning eased it.
PlannedTrajectory replan(const SkillModel& model, const RolloutRequest& request, const PlanOptions& options,
                         const PlanOutcome& outcome);
// The text that identifies a request's plan (every field that shapes it), for such a memo.
std::string plan_key(const RolloutRequest& request, const PlanOptions& options);

}  // namespace mimic::plan
