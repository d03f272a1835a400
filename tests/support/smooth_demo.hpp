#pragma once
// A smooth, analytic 3D pick-and-place demonstration (the benchmark demo of the DMP targets):
// minimum-jerk transport with a lift, yaw 40 -> 0 deg and pitch 0 -> 50 deg, gripper closed for
// the middle 60 %. Starts and ends at rest.
#include "core/demonstration.hpp"
#include "core/geometry/rotation.hpp"

namespace mimic::fixtures {

struct DemoPose {
  Vec3 position;
  Quat orientation;
  double grip;
};

// Pose at t in [0, duration].
DemoPose smooth_demo_at(double t, double duration = 2.0);
// Sampled at `rate` Hz from 0 to duration inclusive.
Demonstration smooth_demo(double duration = 2.0, double rate = 30.0);

// The smooth demo's positions and grip with the orientation a camera sees of a real hand: the
// gripper frame q_hand q_y(pi/2) of a hand turning yaw 40 -> -10 deg, pitch from -> to (degrees)
// with `pitch_bump_deg` more out and back, and rolling 15 deg out and back. (The smooth demo's own orientation is a gripper at pitch 0 to
// 50 deg, that is a hand at pitch -90 to -40 deg: it starts at the hand angles' gimbal lock.)
Demonstration hand_turn_demo(double pitch_from_deg = 10, double pitch_to_deg = 30, double pitch_bump_deg = 0);

// A hand tipping over without twisting: from pitch 45 deg it turns 90 deg (minimum jerk) about a
// fixed horizontal axis tilted `miss_deg` towards the vertical, so its pointing axis passes
// about that far from straight down. Smooth as a rotation; in Z-Y-X angles yaw and roll swing
// by ~180 deg within the pass (the gimbal lock of the hand angles).
Demonstration hand_tip_over_demo(double miss_deg);

}  // namespace mimic::fixtures
