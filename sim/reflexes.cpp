#include "sim/reflexes.hpp"

#include <cmath>
#include <cstdio>

namespace mimic::sim {
namespace {

std::string joint_detail(const std::string& joint, double value, double limit, const char* unit) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s at %.4g %s (limit %.4g %s)", joint.c_str(), value, unit, limit, unit);
  return buf;
}

std::string tool_detail(const char* what, double value, double limit, const char* unit) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%s %.4g %s (limit %.4g %s)", what, value, unit, limit, unit);
  return buf;
}

}  // namespace

ReflexMonitor::ReflexMonitor(const robot::Robot& robot, const JointVector& initial_torque)
    : robot_(&robot), last_tau_(initial_torque) {}

std::optional<Reflex> ReflexMonitor::check(double t, const JointVector& q, const JointVector& qd, const Vector6& twist,
                                           const CartesianTarget& target, const JointVector& tau, double dt) {
  const robot::RobotLimits& l = robot_->limits;
  const auto joint = [&](int i) { return l.joint_names[static_cast<std::size_t>(i)]; };
  std::optional<Reflex> r;
  for (int i = 0; i < kArmDof && !r; ++i) {
    if (q[i] < l.lower[i] || q[i] > l.upper[i])
      r = Reflex{"joint_position_limits_violation", t,
                 joint_detail(joint(i), q[i], q[i] < l.lower[i] ? l.lower[i] : l.upper[i], "rad")};
    else if (std::abs(qd[i]) > l.velocity[i])
      r = Reflex{"joint_velocity_violation", t, joint_detail(joint(i), std::abs(qd[i]), l.velocity[i], "rad/s")};
  }
  if (!r && twist.head<3>().norm() > l.translation.velocity)
    r = Reflex{"cartesian_velocity_violation", t, tool_detail("the tool at", twist.head<3>().norm(), l.translation.velocity, "m/s")};
  if (!r && twist.tail<3>().norm() > l.rotation.velocity)
    r = Reflex{"cartesian_velocity_violation", t, tool_detail("the tool turning at", twist.tail<3>().norm(), l.rotation.velocity, "rad/s")};
  if (!r && target.acceleration.norm() > l.translation.acceleration)
    r = Reflex{"cartesian_motion_generator_velocity_discontinuity", t,
               tool_detail("the commanded acceleration", target.acceleration.norm(), l.translation.acceleration, "m/s^2")};
  if (!r && target.angular_acceleration.norm() > l.rotation.acceleration)
    r = Reflex{"cartesian_motion_generator_velocity_discontinuity", t,
               tool_detail("the commanded angular acceleration", target.angular_acceleration.norm(), l.rotation.acceleration, "rad/s^2")};
  for (int i = 0; i < kArmDof && !r; ++i) {
    const double rate = std::abs(tau[i] - last_tau_[i]) / dt;
    // (A hair of tolerance: a command clipped to a limit, limit_torque, lands on it exactly.)
    if (std::abs(tau[i]) > l.torque[i] * (1 + 1e-9))
      r = Reflex{"tau_j_range_violation", t, joint_detail(joint(i), std::abs(tau[i]), l.torque[i], "Nm")};
    else if (rate > l.torque_rate[i] * (1 + 1e-9))
      r = Reflex{"controller_torque_discontinuity", t, joint_detail(joint(i), rate, l.torque_rate[i], "Nm/s")};
  }
  last_tau_ = tau;
  return r;
}

}  // namespace mimic::sim
