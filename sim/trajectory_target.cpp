#include "sim/trajectory_target.hpp"

#include <algorithm>

namespace mimic::sim {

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
  const auto k = static_cast<std::size_t>(after - s.begin()) - 1;
  const auto alpha = [&](std::size_t i) {
    const std::size_t lo = i == 0 ? 0 : i - 1, hi = std::min(i + 1, s.size() - 1);
    return Eigen::Vector3d((s[hi].angular_velocity - s[lo].angular_velocity) / (s[hi].t - s[lo].t));
  };
  p.target.angular_acceleration = (1 - u) * alpha(k) + u * alpha(k + 1);
  p.gripper_closed = a.gripper > 0.5;
  return p;
}

}  // namespace mimic::sim
