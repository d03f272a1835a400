#include "learn/dmp/euler_angles.hpp"

#include <cmath>
#include <numbers>

#include "core/geometry/rotation.hpp"

namespace mimic {
namespace {

constexpr double kPi = std::numbers::pi;

// At gimbal lock (pitch +-90 deg) only c = yaw - roll (pitch +90) or yaw + roll (pitch -90) is
// determined, and atan2 of two vanishing terms gives neither yaw nor roll: with sin(pitch) = +-1
// the rotation matrix has R01 = -sin c and R11 = cos c, so c is read from those (roll 0).
bool at_gimbal_lock(double pitch) { return std::cos(pitch) < 1e-6; }

Vec3 hand_euler(const Quat& gripper) {
  const Quat h = hand_from_gripper(gripper).normalized();
  const EulerYpr e = euler_from_quat(h);
  if (at_gimbal_lock(e.pitch)) {
    const double r01 = 2 * (h.x() * h.y() - h.w() * h.z()), r11 = 1 - 2 * (h.x() * h.x() + h.z() * h.z());
    return {std::atan2(-r01, r11), e.pitch > 0 ? kPi / 2 : -kPi / 2, 0};
  }
  return {e.yaw, e.pitch, e.roll};
}

// `angle` plus the whole turns that bring it nearest `reference`.
double nearest_turn(double angle, double reference) {
  return angle + 2 * kPi * std::round((reference - angle) / (2 * kPi));
}

}  // namespace

std::vector<Vec3> hand_euler_path(std::span<const Quat> gripper) {
  const std::size_t n = gripper.size();
  std::vector<Vec3> path(n);
  if (n == 0) return path;
  // Anchored at the best-conditioned sample (largest cos(pitch)), then followed both ways: a demo
  // that starts at the lock (a level gripper) takes its first split from the samples after it.
  std::size_t anchor = 0;
  double best = -1;
  for (std::size_t i = 0; i < n; ++i) {
    path[i] = hand_euler(gripper[i]);
    if (const double c = std::cos(path[i][1]); c > best) best = c, anchor = i;
  }
  for (std::size_t i = anchor + 1; i < n; ++i) path[i] = hand_euler_near(gripper[i], path[i - 1]);
  for (std::size_t i = anchor; i-- > 0;) path[i] = hand_euler_near(gripper[i], path[i + 1]);
  return path;
}

Vec3 hand_euler_near(const Quat& gripper, const Vec3& reference) {
  const Vec3 e = hand_euler(gripper);
  if (at_gimbal_lock(e[1])) {
    // The value of yaw -+ roll nearest the reference's, split evenly between its yaw and roll.
    const double sign = e[1] > 0 ? 1.0 : -1.0;
    const double wanted = reference[0] - sign * reference[2];
    const double change = nearest_turn(e[0] - sign * e[2], wanted) - wanted;
    return {reference[0] + change / 2, nearest_turn(sign * kPi / 2, reference[1]), reference[2] - sign * change / 2};
  }
  const Vec3 candidates[2] = {e, Vec3(e[0] + kPi, kPi - e[1], e[2] + kPi)};
  Vec3 best = e;
  double best_distance = INFINITY;
  for (Vec3 c : candidates) {
    for (int a = 0; a < 3; ++a) c[a] = nearest_turn(c[a], reference[a]);
    const double d = (c - reference).squaredNorm();
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

Quat gripper_from_hand_euler(const Vec3& ypr) { return gripper_motion_from_hand_euler(ypr, Vec3::Zero()).orientation; }

Vec3 angular_velocity_from_euler_rates(const Vec3& ypr, const Vec3& rates) {
  return gripper_motion_from_hand_euler(ypr, rates).angular_velocity;
}

GripperMotion gripper_motion_from_hand_euler(const Vec3& ypr, const Vec3& rates) {
  // Half angles for the quaternion; the full yaw and pitch by the double-angle formulas.
  const double sy = std::sin(ypr[0] / 2), cy = std::cos(ypr[0] / 2);
  const double sp = std::sin(ypr[1] / 2), cp = std::cos(ypr[1] / 2);
  const double sr = std::sin(ypr[2] / 2), cr = std::cos(ypr[2] / 2);
  const Quat hand(cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
                  cr * cp * sy - sr * sp * cy);
  const double sin_yaw = 2 * sy * cy, cos_yaw = 1 - 2 * sy * sy;
  const double sin_pitch = 2 * sp * cp, cos_pitch = 1 - 2 * sp * sp;
  // R_z(yaw) y = (-sin yaw, cos yaw, 0); R_z(yaw) R_y(pitch) x = (cos yaw cos pitch, sin yaw cos pitch, -sin pitch).
  return {gripper_from_hand(hand),
          rates[0] * Vec3(0, 0, 1) + rates[1] * Vec3(-sin_yaw, cos_yaw, 0) +
              rates[2] * Vec3(cos_yaw * cos_pitch, sin_yaw * cos_pitch, -sin_pitch)};
}

}  // namespace mimic
