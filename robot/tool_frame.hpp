#pragma once
// From the served gripper frame to the robot's tool (TCP) frame.
//
// A trajectory's orientation is the paper's gripper frame, q_hand * q_y(pi/2), whose x axis is
// the approach (core/geometry/rotation.hpp). The Panda's TCP approaches along its z axis and closes its
// fingers along y, so R_tcp = R_gripper * Ry(-pi/2) Rx(pi): the TCP's z is the gripper's approach,
// its x the hand's fingers, its y the line between thumb and index. A flat hand, fingers along
// +x, gives the pointing-down TCP of the ready pose, diag(1, -1, -1).
#include <Eigen/Geometry>
#include <numbers>

namespace mimic::robot {

inline const Eigen::Quaterniond& tcp_in_gripper() {
  static const Eigen::Quaterniond q =
      Eigen::Quaterniond(Eigen::AngleAxisd(-std::numbers::pi / 2, Eigen::Vector3d::UnitY())) *
      Eigen::Quaterniond(Eigen::AngleAxisd(std::numbers::pi, Eigen::Vector3d::UnitX()));
  return q;
}
inline Eigen::Quaterniond tcp_from_gripper(const Eigen::Quaterniond& gripper) { return (gripper * tcp_in_gripper()).normalized(); }
inline Eigen::Quaterniond gripper_from_tcp(const Eigen::Quaterniond& tcp) {
  return (tcp * tcp_in_gripper().conjugate()).normalized();
}

}  // namespace mimic::robot
