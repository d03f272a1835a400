#pragma once
// Orientation conventions of the paper (docs/paper-fidelity.md), and the Lie-group tools the
// DMPs need. Euler angles are always (yaw psi, pitch theta, roll phi) with
// q = q_z(psi) q_y(theta) q_x(phi): the paper's *expanded* formula, not the product order printed
// above it (q_x q_y q_z), which is a different rotation.
#include <cmath>
#include <span>
#include <vector>

#include "core/geometry/types.hpp"

namespace mimic {

struct EulerYpr {
  double yaw = 0;    // psi, about Z
  double pitch = 0;  // theta, about Y
  double roll = 0;   // phi, about X
};

// The paper's expanded Z-Y-X formula, term by term.
Quat quat_from_euler(const EulerYpr& e);
// Inverse of quat_from_euler; pitch in [-pi/2, pi/2].
EulerYpr euler_from_quat(const Quat& q);

Quat quat_x(double angle);
Quat quat_y(double angle);
Quat quat_z(double angle);

// The paper's gripper rotation q_d = q_h * q_y(pi/2): the gripper's approach axis points down
// when the hand lies flat (right multiplication: about the hand's own Y axis).
Quat gripper_from_hand(const Quat& hand);
// Its inverse, q_d q_y(-pi/2): the frame whose Euler angles the paper's figures show (the
// gripper frame's own sit at gimbal lock when the hand is flat).
Quat hand_from_gripper(const Quat& gripper);

// Logarithmic map of a unit quaternion: the rotation vector divided by two (|v| = angle / 2),
// taking the short way (w >= 0). quat_exp is its inverse.
Vec3 quat_log(const Quat& q);
inline Quat quat_exp(const Vec3& half_rotation_vector);
// Rotation vector (axis * angle) taking a to b in the world frame: 2 log(b * conj(a)).
Vec3 rotation_between(const Quat& a, const Quat& b);
// Angle in radians between two orientations, in [0, pi].
double angular_distance(const Quat& a, const Quat& b);

// Spherical linear interpolation along the shorter arc, t in [0, 1].
Quat slerp(const Quat& a, const Quat& b, double t);

// Removes 2*pi jumps so that consecutive angles differ by less than pi.
void unwrap_angles(std::span<double> angles);
// Flips quaternion signs so that consecutive ones lie in the same hemisphere (q and -q are the
// same rotation; interpolation and differencing need a continuous sign).
void make_hemisphere_continuous(std::span<Quat> quats);

// Inline: a rollout step calls it every millisecond.
inline Quat quat_exp(const Vec3& r) {
  const double n2 = r.squaredNorm();
  if (n2 < 1e-2) {
    // Taylor series of cos |r| and sin |r| / |r|: exact to double precision below |r| = 0.1 (the
    // first omitted term is |r|^10 / 10! < 3e-17), and free of the trigonometric calls that
    // dominate a rollout step. Horner's form with the coefficients as constants: one
    // multiply-add per term on the chain of a quaternion rollout step (a division per term was
    // most of its latency once).
    const double c = 1 + n2 * (-1.0 / 2 + n2 * (1.0 / 24 + n2 * (-1.0 / 720 + n2 * (1.0 / 40320))));
    const double s = 1 + n2 * (-1.0 / 6 + n2 * (1.0 / 120 + n2 * (-1.0 / 5040 + n2 * (1.0 / 362880))));
    return Quat(c, s * r.x(), s * r.y(), s * r.z());
  }
  const double n = std::sqrt(n2);
  const double s = std::sin(n) / n;
  return Quat(std::cos(n), s * r.x(), s * r.y(), s * r.z());
}

}  // namespace mimic
