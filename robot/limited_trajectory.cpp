#include "robot/limited_trajectory.hpp"

#include <cmath>
#include <cstdio>


namespace mimic::robot {
namespace {

std::string seconds(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f s", t);
  return buf;
}

struct Checked {
  JointPath path;
  std::optional<RateProfile> profile;
};

// The joint path (with the arm's start) and the rates of `t`; throws LimitError when a pose is
// out of reach. `known`: its start, already found (the gripper symmetry's choice).
Checked check(const Robot& robot, const Trajectory& t, const LimitOptions& o, JointVector& start_q,
              std::optional<PathStart> known = std::nullopt) {
  Checked c;
  if (!o.joint_check) {
    c.profile.emplace(robot, t, nullptr, o.ease.in, o.ease.out);
    return c;
  }
  const TrajectorySample& first = t.samples.front();
  auto start = known ? std::move(known)
                     : path_start(robot, t, check_stride(t, o.check_spacing), robot.limits.joint_position_margin);
  if (!start)
    throw LimitError(LimitError::Kind::unreachable, "start",
                     "the first pose, at t = " + seconds(first.t) + ", is out of the robot's reach", std::nullopt, first.t);
  start_q = start->start.q;
  c.path = std::move(start->path);
  if (c.path.unreachable_at) {
    // A joint past its range on the way there is the first problem, and the one to name.
    JointPath before = c.path;
    before.unreachable_at.reset();
    if (before.q.size() >= 3) {
      const Feasibility f = RateProfile(robot, t, &before, o.ease.in, false).at(1.0);
      if (!f.within(Limit::joint_position))
        throw LimitError(LimitError::Kind::limit, "goal", describe_peak(robot.limits, Limit::joint_position, f[Limit::joint_position]) +
                                                              ": no timing cures a pose the arm cannot take",
                         Limit::joint_position, f[Limit::joint_position].t);
    }
    throw LimitError(LimitError::Kind::unreachable, *c.path.unreachable_at <= first.t ? "start" : "goal",
                     "the path is out of the robot's reach at t = " + seconds(*c.path.unreachable_at) + ": " +
                         c.path.unreachable_reason,
                     std::nullopt, *c.path.unreachable_at);
  }
  c.profile.emplace(robot, t, &c.path, o.ease.in, o.ease.out);
  return c;
}

[[noreturn]] void refuse(const Robot& robot, const Feasibility& f, Limit l, const std::string& remedy) {
  throw LimitError(LimitError::Kind::limit, l == Limit::joint_position ? "goal" : "duration",
                   describe_peak(robot.limits, l, f[l]) + remedy, l, f[l].t);
}

}  // namespace

LimitedTrajectory limit_trajectory(const Robot& robot, const TrajectoryMaker& make, const LimitOptions& options) {
  LimitedTrajectory out;
  const auto make_eased = [&](double factor) {
    make(factor, out.trajectory);
    if (out.trajectory.samples.empty()) throw InputError("trajectory", "has no samples");
    out.eased = ease_ends(out.trajectory, options.ease);
  };
  make_eased(1.0);
  // The gripper's symmetry, chosen once for the movement (a slower rollout is the same path).
  std::optional<PathStart> known;
  if (options.joint_check && options.gripper_symmetry) {
    auto chosen = symmetric_path_start(robot, out.trajectory, check_stride(out.trajectory, options.check_spacing),
                                       robot.limits.joint_position_margin);
    if (chosen) {
      out.turned_about_approach = chosen->turned;
      if (chosen->turned) turn_about_approach(out.trajectory);
      known = std::move(chosen->start);
    }
  }
  Checked c = check(robot, out.trajectory, options, out.start_q, std::move(known));
  out.feasibility = c.profile->at(1.0);
  if (!out.feasibility.within(Limit::joint_position))
    refuse(robot, out.feasibility, Limit::joint_position, ": no timing cures a pose the arm cannot take");
  const std::optional<TimeScale> least = c.profile->least_factor();
  if (!least) refuse(robot, out.feasibility, Limit::joint_torque, ": gravity alone needs more torque there than the joint has");
  if (least->factor <= 1) return out;
  if (!options.time_scaling) {
    if (out.feasibility.within_limits()) return out;  // within every limit, if nearer than limit_fraction
    char remedy[160];
    std::snprintf(remedy, sizeof remedy, ": time_scaling=off; %.3gx the duration would be within every limit", least->factor);
    refuse(robot, out.feasibility, out.feasibility.worst(), remedy);
  }
  double factor = least->factor;
  const std::optional<Limit> binding = least->binding;
  for (int attempt = 0; attempt < 8; ++attempt) {
    if (factor > options.max_factor) {
      char remedy[200];
      std::snprintf(remedy, sizeof remedy, ": it would need %.3gx the duration, more than the %.3gx allowed (a path near a singularity?)",
                    factor, options.max_factor);
      refuse(robot, out.feasibility, *binding, remedy);
    }
    make_eased(factor);
    if (out.turned_about_approach) turn_about_approach(out.trajectory);
    // The slower trajectory checked as it is served (its samples fall elsewhere on the path).
    Checked slower = check(robot, out.trajectory, options, out.start_q);
    out.feasibility = slower.profile->at(1.0);
    out.scale = {factor, binding};
    const std::optional<TimeScale> more = slower.profile->least_factor();
    // Served only within limit_fraction of every limit: a trajectory scaled to just under a limit
    // is tracked over it (a tracking error of 0.1 % tripped joint 5's velocity reflex at 2.612
    // against 2.61 rad/s, docs/robot.md). Over the fraction: a little slower still. The square of
    // the factor asked for, since a rate near the eased ends falls only as 1 / factor (the ease's
    // own time does not scale); up to 8 tries.
    if (!more || more->factor <= 1) return out;
    factor *= more->factor * more->factor;
  }
  if (out.feasibility.within_limits()) return out;
  refuse(robot, out.feasibility, out.feasibility.worst(), ": time scaling did not converge");
}

Assessment assess_trajectory(const Robot& robot, const Trajectory& trajectory, const LimitOptions& options) {
  Assessment a;
  if (trajectory.samples.empty()) throw InputError("trajectory", "has no samples");
  try {
    Checked c = check(robot, trajectory, options, a.start_q);
    a.feasibility = c.profile->at(1.0);
  } catch (const LimitError& e) {
    a.unreachable_at = e.t();
    a.unreachable_reason = e.reason();
    a.feasibility = RateProfile(robot, trajectory, nullptr, options.ease.in, options.ease.out).at(1.0);
  }
  return a;
}

}  // namespace mimic::robot
