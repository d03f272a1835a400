#include "plan/limited_rollout.hpp"

#include <algorithm>
#include <cstdio>
#include <utility>

#include "learn/avoidance/obstacle_coupling.hpp"
#include "plan/obstacle_detour.hpp"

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

// Units of tau: how long past tau a coupled rollout may settle onto the goal (a plain one: the
// request's max_overtime, default 0.1). The coupling brakes an approach near an obstacle, and at
// rest it is zero, so the DMP's spring then brings the path to the goal: given the time, a
// coupled path ends within the request's goal_tolerance as a plain one does (docs/dmp.md#coupling-terms).
constexpr double kCoupledOvertime = 0.5;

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
  o.planned.avoidance = planned.avoidance;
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
  // Coupled as planning coupled it (the strength it chose).
  std::optional<GripperShape> shape;
  std::optional<avoidance::ObstacleCoupling> coupling;
  RolloutRequest coupled = request;
  if (out.avoidance && out.avoidance->lambda > 0) {
    shape = gripper_shape_of(options.obstacles);
    coupling.emplace(options.obstacles.obstacles, *shape, model.stiffness(), avoidance::CouplingGains{out.avoidance->lambda});
    coupled.coupling = &*coupling;
    coupled.max_overtime = std::max(coupled.max_overtime, kCoupledOvertime);
  }
  rollout_into(model, factor == 1 ? coupled : time_scaled(coupled, factor, model.skill().tau), out.limited.trajectory);
  if (out.avoidance && !out.avoidance->detours.empty())
    avoidance::apply_detours(out.limited.trajectory, out.avoidance->detours, factor * request.duration.value_or(model.skill().tau));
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
  if (!o.obstacles.obstacles.empty()) {
    // The strength is what planning chooses, so the key holds what it chooses from.
    const GripperShape shape = gripper_shape_of(o.obstacles);
    avoidance::ObstacleCoupling(o.obstacles.obstacles, shape, 1.0).append_key(k);
    if (o.obstacles.held_size) num(o.obstacles.held_size->x()), num(o.obstacles.held_size->y()), num(o.obstacles.held_size->z());
    k += ';';
  }
  return k;
}

namespace {

// m: beyond each margin, what the strength is chosen to keep where it can (docs/obstacles.md#allowance):
// what the plan's model of the gripper does not know, the arm's tracking error (a few mm on a
// carry, docs/simulator.md); chosen when the held box was centred on the TCP, to cover the
// object hanging lower in the pads too, which the held box now does (robot/held_grip.hpp). A path
// that keeps the margins only is still clear: the margin is the request's.
constexpr double kExecutionAllowance = 0.015;

// Some obstacle is within its margin of the gripper at the goal, posed as the plain rollout
// ends there (its last sample's orientation and gripper, at the goal itself).
bool goal_within_a_margin(const SkillModel& model, const RolloutRequest& request, const Trajectory& plain,
                          const std::vector<Obstacle>& obstacles, const GripperShape& shape) {
  if (plain.samples.empty()) return false;
  Trajectory at_goal;
  at_goal.samples = {plain.samples.back()};
  at_goal.samples[0].position = request.goal.value_or(model.skill().goal);
  return avoidance::worst_slack(avoidance::clearances(at_goal, obstacles, shape), obstacles) < 0;
}

// The request's rollout within the robot's limits, with `detours` added to it in its phase time
// (so every time-scaled rollout gets the same path).
PlannedTrajectory plan_uncoupled(const SkillModel& model, const RolloutRequest& request, const robot::Robot& robot,
                                 const PlanOptions& options, const std::vector<avoidance::Detour>& detours = {}) {
  PlannedTrajectory out;
  out.requested_duration = request.duration.value_or(model.skill().tau);
  out.limits_applied = options.limits;
  if (!options.limits) {
    rollout_into(model, request, out.limited.trajectory);
    if (!detours.empty()) avoidance::apply_detours(out.limited.trajectory, detours, out.requested_duration);
    return out;
  }
  const robot::LimitOptions check = check_options(request, options);
  out.limited = robot::limit_trajectory(
      robot,
      [&](double factor, Trajectory& t) {
        rollout_into(model, factor == 1 ? request : time_scaled(request, factor, model.skill().tau), t);
        if (!detours.empty()) avoidance::apply_detours(t, detours, factor * out.requested_duration);
      },
      check);
  return out;
}

// One way of making the path: a coupling strength (0: none), or the plain rollout with detours.
struct Candidate {
  double slack = 0;  // m: the rollout's smallest clearance less its margin
  double lambda = 0;
  std::vector<avoidance::Detour> detours;
  std::optional<PlannedTrajectory> planned;  // where already planned within the limits
  bool reaches = true;  // ends at the goal as the plain rollout does
};

}  // namespace

PlannedTrajectory plan_trajectory(const SkillModel& model, const RolloutRequest& request, const robot::Robot& robot,
                                  const PlanOptions& options) {
  if (options.obstacles.obstacles.empty()) return plan_uncoupled(model, request, robot, options);
  const std::vector<Obstacle>& obstacles = options.obstacles.obstacles;
  const GripperShape shape = gripper_shape_of(options.obstacles, &robot);
  // The plain rollout if it keeps every margin with kExecutionAllowance to spare; else the plain
  // rollout with detours that do (docs/dmp.md#detours); else the least strength whose rollout
  // does (the rollout alone: cheap, and the same path the time-scaled one follows); else the
  // first of these that keeps the margins; failing that, the strengths tried from the one that comes nearest to
  // keeping them. The first of these the robot can follow is planned (a strong push can take the
  // arm out of reach: then a weaker one, down to the plain DMP). An obstacle within its margin of
  // the gripper at the goal itself is kept by no path that does the task: a coupled rollout
  // "keeps" it only by stopping short, braked on its approach, so the plain path is the answer
  // there, and not clear.
  Trajectory raw;
  std::vector<Candidate> tried;
  double plain_goal_distance = 0;  // m: where the plain rollout ends, or the tolerance if nearer
  for (const double lambda : coupling_schedule()) {
    RolloutRequest r = request;
    std::optional<avoidance::ObstacleCoupling> coupling;
    if (lambda > 0) {
      coupling.emplace(obstacles, shape, model.stiffness(), avoidance::CouplingGains{lambda});
      r.coupling = &*coupling;
      r.max_overtime = std::max(r.max_overtime, kCoupledOvertime);
    }
    rollout_into(model, r, raw);
    // A coupled rollout braked short of the goal (farther than the request's tolerance, where
    // the plain one is within it) does not do the task: it keeps no margin that counts.
    if (lambda == 0) plain_goal_distance = std::max(raw.goal_distance, request.goal_tolerance);
    const bool reaches = raw.goal_distance <= plain_goal_distance;
    tried.push_back({avoidance::worst_slack(avoidance::clearances(raw, obstacles, shape), obstacles), lambda, {}, {}, reaches});
    if (reaches && tried.back().slack >= kExecutionAllowance) break;
    if (lambda == 0) {
      if (goal_within_a_margin(model, request, raw, obstacles, shape)) break;
      // The plain path with detours where it comes within a margin (plan/obstacle_detour.hpp),
      // tried before the coupling: it keeps the demonstration's path everywhere else and ends
      // where the plain path ends. Each is planned at once; one the arm cannot follow (out of
      // reach high over the carry) is dropped and the search tried again the other way, then
      // keeping the margins only; the first the arm follows is a candidate, and if it keeps the
      // allowance too, the plan.
      const double tau = request.duration.value_or(model.skill().tau);
      std::vector<avoidance::Detour> last;
      for (const auto& [directions, spare] : {std::pair(detour_any, kExecutionAllowance), std::pair(detour_across, kExecutionAllowance),
                                              std::pair(detour_up, kExecutionAllowance), std::pair(detour_any, 0.0),
                                              std::pair(detour_across, 0.0), std::pair(detour_up, 0.0)}) {
        DetourSearch found = find_detours(raw, tau, obstacles, shape, spare, directions);
        if (found.detours.empty() || found.worst_slack < 0) continue;
        if (found.detours == last) continue;  // the same detours as the last, which the arm cannot follow
        last = found.detours;
        try {
          PlannedTrajectory planned = plan_uncoupled(model, request, robot, options, found.detours);
          tried.push_back({found.worst_slack, 0, std::move(found.detours), std::move(planned), true});
          break;
        } catch (const robot::LimitError&) {
        }
      }
      if (!tried.empty() && tried.back().planned && tried.back().slack >= kExecutionAllowance) break;
    }
  }
  // Best first: the first tried that keeps the allowance too, then the first that keeps the
  // margins (each ending at the goal), then the nearest to keeping them, those that end at the
  // goal first.
  const auto rank = [](const Candidate& c) { return !c.reaches ? 0 : c.slack >= kExecutionAllowance ? 2 : c.slack >= 0 ? 1 : 0; };
  std::stable_sort(tried.begin(), tried.end(), [&](const Candidate& x, const Candidate& y) {
    if (rank(x) != rank(y)) return rank(x) > rank(y);
    if (rank(x) > 0) return false;
    if (x.reaches != y.reaches) return x.reaches;
    return x.slack > y.slack;
  });
  PlannedTrajectory out;
  std::size_t chosen = 0;
  for (std::size_t i = 0; i < tried.size(); ++i) {
    chosen = i;
    if (tried[i].planned) {
      out = std::move(*tried[i].planned);
      break;
    }
    RolloutRequest r = request;
    std::optional<avoidance::ObstacleCoupling> coupling;
    if (tried[i].lambda > 0) {
      coupling.emplace(obstacles, shape, model.stiffness(), avoidance::CouplingGains{tried[i].lambda});
      r.coupling = &*coupling;
      r.max_overtime = std::max(r.max_overtime, kCoupledOvertime);
    }
    try {
      out = plan_uncoupled(model, r, robot, options, tried[i].detours);
      break;
    } catch (const robot::LimitError&) {
      if (i + 1 == tried.size()) throw;
    }
  }
  AvoidanceOutcome a;
  a.lambda = tried[chosen].lambda;
  a.detours = std::move(tried[chosen].detours);
  a.clearances = avoidance::clearances(out.limited.trajectory, obstacles, shape);  // of what is served
  a.clear = tried[chosen].reaches && avoidance::worst_slack(a.clearances, obstacles) >= 0;
  out.avoidance = std::move(a);
  return out;
}

}  // namespace mimic::plan
