#include "plan/limited_rollout.hpp"

namespace mimic::plan {

PlanOptions plan_options(const std::optional<std::string>& limits, const std::optional<std::string>& time_scaling,
                         const robot::Robot& robot) {
  PlanOptions o;
  if (limits) {
    if (*limits == "none") o.limits = false;
    else if (*limits != robot.name) throw InputError("limits", "must be " + robot.name + " (the robot's limits, the default) or none");
  }
  if (time_scaling) {
    if (*time_scaling == "off") o.check.time_scaling = false;
    else if (*time_scaling != "on") throw InputError("time_scaling", "must be on (the default) or off");
    if (!o.limits) throw InputError("time_scaling", "scales a trajectory to the robot's limits: not with limits=none");
  }
  return o;
}

PlannedTrajectory plan_trajectory(const SkillModel& model, const RolloutRequest& request, const robot::Robot& robot,
                                  const PlanOptions& options) {
  PlannedTrajectory out;
  out.requested_duration = request.duration.value_or(model.skill().tau);
  out.limits_applied = options.limits;
  if (!options.limits) {
    rollout_into(model, request, out.limited.trajectory);
    return out;
  }
  robot::LimitOptions check = options.check;
  // A moving start (replanning) continues the robot's motion, and a segment is not the end of one.
  check.ease.in = check.ease.in && (!request.start_velocity || request.start_velocity->isZero());
  check.ease.out = check.ease.out && !request.segment;
  out.limited = robot::limit_trajectory(
      robot,
      [&](double factor, Trajectory& t) {
        rollout_into(model, factor == 1 ? request : time_scaled(request, factor, model.skill().tau), t);
      },
      check);
  return out;
}

}  // namespace mimic::plan
