#include "core/geometry/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mimic {

Quat quat_from_euler(const EulerYpr& e) {
  const double cf = std::cos(e.roll / 2), sf = std::sin(e.roll / 2);
  const double ct = std::cos(e.pitch / 2), st = std::sin(e.pitch / 2);
  const double cp = std::cos(e.yaw / 2), sp = std::sin(e.yaw / 2);
  return Quat(cf * ct * cp + sf * st * sp,   // w
              sf * ct * cp - cf * st * sp,   // x
              cf * st * cp + sf * ct * sp,   // y
              cf * ct * sp - sf * st * cp);  // z
}

EulerYpr euler_from_quat(const Quat& qin) {
  const Quat q = qin.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  EulerYpr e;
  e.roll = std::atan2(2 * (w * x + y * z), 1 - 2 * (x * x + y * y));
  const double sp = std::clamp(2 * (w * y - z * x), -1.0, 1.0);
  e.pitch = std::asin(sp);
  e.yaw = std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  return e;
}

Quat quat_x(double a) { return Quat(std::cos(a / 2), std::sin(a / 2), 0, 0); }
Quat quat_y(double a) { return Quat(std::cos(a / 2), 0, std::sin(a / 2), 0); }
Quat quat_z(double a) { return Quat(std::cos(a / 2), 0, 0, std::sin(a / 2)); }

Quat gripper_from_hand(const Quat& hand) { return hand * quat_y(std::numbers::pi / 2); }
Quat hand_from_gripper(const Quat& gripper) { return gripper * quat_y(-std::numbers::pi / 2); }

Vec3 quat_log(const Quat& qin) {
  Quat q = qin.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double n = v.norm();
  if (n < 1e-12) return v;  // first-order: log(q) ~ v near identity
  return std::atan2(n, q.w()) / n * v;
}

Vec3 rotation_between(const Quat& a, const Quat& b) { return 2 * quat_log(b * a.conjugate()); }

double angular_distance(const Quat& a, const Quat& b) { return rotation_between(a, b).norm(); }

Quat slerp(const Quat& a, const Quat& b, double t) {
  Quat bb = b;
  if (a.dot(b) < 0) bb.coeffs() = -b.coeffs();
  return (a * quat_exp(t * quat_log(a.conjugate() * bb))).normalized();
}

void unwrap_angles(std::span<double> angles) {
  constexpr double two_pi = 2 * std::numbers::pi;
  for (std::size_t i = 1; i < angles.size(); ++i) {
    const double d = angles[i] - angles[i - 1];
    angles[i] -= two_pi * std::round(d / two_pi);
  }
}

void make_hemisphere_continuous(std::span<Quat> quats) {
  for (std::size_t i = 1; i < quats.size(); ++i)
    if (quats[i].dot(quats[i - 1]) < 0) quats[i].coeffs() = -quats[i].coeffs();
}

}  // namespace mimic
