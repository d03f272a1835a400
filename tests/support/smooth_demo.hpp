#pragma once
// A smooth, analytic 3D pick-and-place demonstration (the benchmark demo of the DMP targets):
// minimum-jerk transport with a lift, yaw 40 -> 0 deg and pitch 0 -> 50 deg, gripper closed for
// the middle 60 %. Starts and ends at rest.
#include "core/demonstration.hpp"
#include "core/rotation.hpp"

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

}  // namespace mimic::fixtures
