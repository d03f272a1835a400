#include "sim/trajectory_target.hpp"

#include <algorithm>
#include <numbers>

namespace mimic::sim {

namespace {
// R_tcp = R_gripper * Ry(-pi/2) Rx(pi) (the header says why).
const Eigen::Quaterniond kTcpInGripper =
    Eigen::Quaterniond(Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitY())) *
    Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
}  // namespace

Eigen::Quaterniond tcp_from_gripper(const Eigen::Quaterniond& gripper) { return (gripper * kTcpInGripper).normalized(); }
Eigen::Quaterniond gripper_from_tcp(const Eigen::Quaterniond& tcp) {
  return (tcp * kTcpInGripper.conjugate()).normalized();
}

TrajectoryPoint trajectory_point(const Trajectory& trajectory, double t) {
  const auto& s = trajectory.samples;
  TrajectoryPoint p;
  if (s.empty()) return p;
  const auto at_rest = [&](const TrajectorySample& a) {
    p.target.position = a.position;
    p.target.orientation = tcp_from_gripper(a.orientation);
    p.gripper_closed = a.gripper > 0.5;
    return p;
  };
  if (t <= s.front().t) return at_rest(s.front());
  if (t >= s.back().t) return at_rest(s.back());
  const auto after = std::upper_bound(s.begin(), s.end(), t, [](double v, const TrajectorySample& x) { return v < x.t; });
  const TrajectorySample& a = *(after - 1);
  const TrajectorySample& b = *after;
  const double h = b.t - a.t, u = (t - a.t) / h;
  const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u, h01 = -2 * u * u * u + 3 * u * u,
               h11 = u * u * u - u * u;
  p.target.position = h00 * a.position + h10 * h * a.velocity + h01 * b.position + h11 * h * b.velocity;
  p.target.velocity = (1 - u) * a.velocity + u * b.velocity;
  p.target.acceleration = (1 - u) * a.acceleration + u * b.acceleration;
  p.target.orientation = tcp_from_gripper(a.orientation.slerp(u, b.orientation));
  p.target.angular_velocity = (1 - u) * a.angular_velocity + u * b.angular_velocity;
  p.target.angular_acceleration = (b.angular_velocity - a.angular_velocity) / h;
  p.gripper_closed = a.gripper > 0.5;
  return p;
}

}  // namespace mimic::sim
