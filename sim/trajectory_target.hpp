#pragma once
// From a served trajectory to the controller's target at any instant of the 1 kHz loop.
//
// A trajectory's orientation is the paper's gripper frame, q_hand * q_y(pi/2), whose x axis is
// the approach (core/rotation.hpp). The Panda's TCP approaches along its z axis and closes its
// fingers along y, so R_tcp = R_gripper * Ry(-pi/2) Rx(pi): the TCP's z is the gripper's approach,
// its x the hand's fingers, its y the line between thumb and index. A flat hand, fingers along
// +x, gives the pointing-down TCP of the ready pose, diag(1, -1, -1).
#include "core/trajectory.hpp"
#include "sim/impedance_controller.hpp"

namespace mimic::sim {

Eigen::Quaterniond tcp_from_gripper(const Eigen::Quaterniond& gripper);
Eigen::Quaterniond gripper_from_tcp(const Eigen::Quaterniond& tcp);  // the inverse

struct TrajectoryPoint {
  CartesianTarget target;  // TCP
  bool gripper_closed = false;
};

// Position by cubic Hermite between samples (their positions and velocities), velocity and
// acceleration linearly, orientation by slerp; angular acceleration is the samples' angular
// velocity difference. Before the first sample the first, after the last the last at rest.
TrajectoryPoint trajectory_point(const Trajectory& trajectory, double t);

}  // namespace mimic::sim
