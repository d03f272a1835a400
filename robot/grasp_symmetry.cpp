#include "robot/grasp_symmetry.hpp"

#include <algorithm>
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
  // Tried turned too where the made one leaves a joint's range, or keeps it only on a path that
  // needs more slowing than a posture search is spent for (near a singularity: the turned wrist
  // is pi away, and its natural start may pass the same tool path far from it; docs/robot.md).
  if (direct && fits(*direct, margin) && direct->rate_factor <= kSearchPostureAbove) return SymmetricStart{std::move(*direct), false};
  Trajectory turned = trajectory;
  turn_about_approach(turned);
  std::optional<PathStart> other = path_start(robot, turned, stride, margin);
  if (!other) {
    if (!direct) return std::nullopt;
    return SymmetricStart{std::move(*direct), false};
  }
  // As path_start ranks: reaching further along the path first, then keeping the margin; of two
  // that keep it, the least slowing (alike up to kSearchPostureAbove), then the larger margin; of
  // two that do not, the larger margin. The made one wins a tie.
  const auto better = [&](const PathStart& a, const PathStart& b) {
    if (reach(a) != reach(b)) return reach(a) > reach(b);
    if (fits(a, margin) != fits(b, margin)) return fits(a, margin);
    if (fits(a, margin)) {
      const double sa = std::max(a.rate_factor, kSearchPostureAbove), sb = std::max(b.rate_factor, kSearchPostureAbove);
      if (sa != sb) return sa < sb;
    }
    return a.margin > b.margin;
  };
  if (!direct || better(*other, *direct)) return SymmetricStart{std::move(*other), true};
  return SymmetricStart{std::move(*direct), false};
}

}  // namespace mimic::robot
