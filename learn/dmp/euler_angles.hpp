#pragma once
// The Euler-angle orientation DMP's coordinates (orientation=euler, docs/dmp.md#orientation-orientation):
// the paper's conclusion learns yaw, pitch and roll with its modified DMP. The angles are those of
// the *hand* frame q_h = q_d q_y(-pi/2): the served gripper frame q_d of a flat hand has pitch
// +90 deg, where Z-Y-X angles are at gimbal lock, while the hand's own angles sit at pitch 0.
// Angles are Vec3(yaw, pitch, roll) as in core/geometry/rotation.hpp (q = q_z q_y q_x).
#include <span>
#include <vector>

#include "core/geometry/types.hpp"

namespace mimic {

// The hand frame's angles along a path of gripper orientations, continuous so that a DMP can
// interpolate them: from the best-conditioned sample (pitch farthest from +-90 deg) each sample
// takes the angles nearest (hand_euler_near) its neighbour's, forwards and backwards. That
// unwraps yaw and roll, lets the pitch pass +-90 deg on the other Z-Y-X branch instead of
// jumping, and gives samples at the lock the split of the samples beside them.
std::vector<Vec3> hand_euler_path(std::span<const Quat> gripper);

// The hand frame's angles of one gripper orientation: of the two Z-Y-X solutions
// (psi, theta, phi) and (psi + pi, pi - theta, phi + pi), each shifted by whole turns, the one
// nearest `reference` (so a requested goal turns the short way from the demo's own angles). At
// pitch +-90 deg, where only yaw -+ roll is determined, the split nearest `reference`.
Vec3 hand_euler_near(const Quat& gripper, const Vec3& reference);

// The gripper orientation q_z(yaw) q_y(pitch) q_x(roll) q_y(pi/2).
Quat gripper_from_hand_euler(const Vec3& ypr);

// The world-frame angular velocity of a frame whose Z-Y-X angles change at `rates` (rad/s):
// yaw' z + pitch' R_z y + roll' R_z R_y x. The same for hand and gripper (the quarter turn between
// them is constant).
Vec3 angular_velocity_from_euler_rates(const Vec3& ypr, const Vec3& rates);

// Both at once, from one sine and cosine per angle (a rollout's output sample needs both).
struct GripperMotion {
  Quat orientation;
  Vec3 angular_velocity;
};
GripperMotion gripper_motion_from_hand_euler(const Vec3& ypr, const Vec3& rates);

}  // namespace mimic
