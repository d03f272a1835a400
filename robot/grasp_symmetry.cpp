#include "robot/grasp_symmetry.hpp"

#include <limits>
#include <numbers>

#include "robot/tool_frame.hpp"

namespace mimic::robot {

Eigen::Quaterniond turned_about_approach(const Eigen::Quaterniond& gripper) {
  static const Eigen::Quaterniond half_turn(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitZ()));
  return gripper_from_tcp(tcp_from_gripper(gripper) * half_turn);
}

void turn_about_approach(Trajectory& trajectory) {
  for (TrajectorySample& s : trajectory.samples) s.orientation = turned_about_approach(s.orientation);
}

namespace {

bool fits(const PathStart& p, double margin) { return !p.path.unreachable_at && p.margin >= margin; }
double reach(const PathStart& p) {
  return p.path.unreachable_at ? *p.path.unreachable_at : std::numeric_limits<double>::infinity();
}

}  // namespace

std::optional<SymmetricStart> symmetric_path_start(const Robot& robot, const Trajectory& trajectory, std::size_t stride,
                                                   double margin) {
  std::optional<PathStart> direct = path_start(robot, trajectory, stride, margin);
  if (direct && fits(*direct, margin)) return SymmetricStart{std::move(*direct), false};
  Trajectory turned = trajectory;
  turn_about_approach(turned);
  std::optional<PathStart> other = path_start(robot, turned, stride, margin);
  if (!other) {
    if (!direct) return std::nullopt;
    return SymmetricStart{std::move(*direct), false};
  }
  // Reaching further along the path ranks first, then the margin kept (as path_start ranks).
  const bool take_turned = !direct || reach(*other) > reach(*direct) || (reach(*other) == reach(*direct) && other->margin > direct->margin);
  if (take_turned) return SymmetricStart{std::move(*other), true};
  return SymmetricStart{std::move(*direct), false};
}

}  // namespace mimic::robot
