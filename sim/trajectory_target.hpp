#pragma once
// From a served trajectory to the controller's target at any instant of the 1 kHz loop (the
// served gripper frame to the TCP: robot/tool_frame.hpp).
#include "core/trajectory.hpp"
#include "robot/tool_frame.hpp"
#include "sim/impedance_controller.hpp"

namespace mimic::sim {

using robot::gripper_from_tcp;
using robot::tcp_from_gripper;

struct TrajectoryPoint {
  CartesianTarget target;  // TCP
  bool gripper_closed = false;
};

// Position by cubic Hermite between samples (their positions and velocities), velocity and
// acceleration linearly, orientation by slerp; angular acceleration linearly between the samples'
// (central differences of their angular velocities). Before the first sample the first, after
// the last the last at rest.
TrajectoryPoint trajectory_point(const Trajectory& trajectory, double t);

}  // namespace mimic::sim
