#include "plan/limited_rollout.hpp"

#include <cstdio>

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

namespace {

// A moving start (replanning) continues the robot's motion, and a segment is not the end of one.
robot::LimitOptions check_options(const RolloutRequest& request, const PlanOptions& options) {
  robot::LimitOptions check = options.check;
  check.ease.in = check.ease.in && (!request.start_velocity || request.start_velocity->isZero());
  check.ease.out = check.ease.out && !request.segment;
  return check;
}

}  // namespace

PlanOutcome outcome_of(const PlannedTrajectory& planned) {
  PlanOutcome o;
  o.planned.limited.feasibility = planned.limited.feasibility;
  o.planned.limited.scale = planned.limited.scale;
  o.planned.limited.eased = planned.limited.eased;
  o.planned.limited.start_q = planned.limited.start_q;
  o.planned.limited.turned_about_approach = planned.limited.turned_about_approach;
  o.planned.requested_duration = planned.requested_duration;
  o.planned.limits_applied = planned.limits_applied;
  return o;
}

PlannedTrajectory replan(const SkillModel& model, const RolloutRequest& request, const PlanOptions& options,
                         const PlanOutcome& outcome) {
  if (outcome.refused_message) {
    throw robot::LimitError(outcome.unreachable ? robot::LimitError::Kind::unreachable : robot::LimitError::Kind::limit,
                            *outcome.refused_field, *outcome.refused_message, std::nullopt, 0);
  }
  PlannedTrajectory out = outcome.planned;
  const double factor = out.limited.scale.factor;
  rollout_into(model, factor == 1 ? request : time_scaled(request, factor, model.skill().tau), out.limited.trajectory);
  if (out.limits_applied) robot::ease_ends(out.limited.trajectory, check_options(request, options).ease);
  if (out.limited.turned_about_approach) robot::turn_about_approach(out.limited.trajectory);
  return out;
}

std::string plan_key(const RolloutRequest& r, const PlanOptions& o) {
  std::string k;
  char buf[64];
  const auto num = [&](double v) {
    k.append(buf, static_cast<std::size_t>(std::snprintf(buf, sizeof buf, "%.17g,", v)));
  };
  const auto vec = [&](const std::optional<Vec3>& v) {
    if (v) num(v->x()), num(v->y()), num(v->z());
    k += ';';
  };
  const auto quat = [&](const std::optional<Quat>& q) {
    if (q) num(q->w()), num(q->x()), num(q->y()), num(q->z());
    k += ';';
  };
  vec(r.start);
  vec(r.goal);
  vec(r.start_velocity);
  quat(r.start_orientation);
  quat(r.goal_orientation);
  num(r.duration.value_or(-1));
  num(r.dt);
  num(r.goal_tolerance);
  num(r.continue_past_tau);
  num(r.max_overtime);
  num(r.start_time);
  num(r.segment.value_or(-1));
  num(r.max_substep);
  num(static_cast<double>(r.max_samples));
  num(o.limits);
  num(o.check.time_scaling);
  num(o.check.joint_check);
  return k;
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
  const robot::LimitOptions check = check_options(request, options);
  out.limited = robot::limit_trajectory(
      robot,
      [&](double factor, Trajectory& t) {
        rollout_into(model, factor == 1 ? request : time_scaled(request, factor, model.skill().tau), t);
      },
      check);
  return out;
}

}  // namespace mimic::plan
