#pragma once
// The controller's model of the arm: the serial chain from the base link to the tool frame, its
// kinematics (forward kinematics, the tool Jacobian) and rigid-body dynamics (recursive
// Newton-Euler: gravity, Coriolis and centrifugal torques, the mass matrix), written here rather
// than taken from Bullet, whose inverse-dynamics headers Debian does not ship.
//
// Pinocchio's split: an ArmModel is immutable and shared; an ArmData holds one evaluation's
// scratch (frames, velocities, Jacobian), so a 1 kHz loop allocates nothing.
//
// Links rigidly attached to a chain link (fixed joints, and joints off the chain such as the
// fingers, frozen at zero) are lumped into that link's inertia.
#include <Eigen/Geometry>
#include <array>
#include <string_view>

#include "robot/robot_description.hpp"

namespace mimic::robot {

inline constexpr int kArmDof = 7;
using JointVector = Eigen::Matrix<double, kArmDof, 1>;
using JointMatrix = Eigen::Matrix<double, kArmDof, kArmDof>;
using Jacobian = Eigen::Matrix<double, 6, kArmDof>;  // rows: linear velocity, angular velocity
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

struct ArmBody {
  Eigen::Isometry3d joint_origin;  // this joint's frame at q = 0, in the previous body's frame
  Eigen::Vector3d axis;            // revolute axis, in this body's frame
  double mass = 0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      // this body's frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the CoM
};

class ArmModel {
 public:
  // The chain from `base` to `tool`; it must pass exactly kArmDof revolute joints.
  static ArmModel from_description(const RobotDescription& d, std::string_view base, std::string_view tool);
  static const ArmModel& panda();  // panda_link0 -> panda_tcp

  std::array<ArmBody, kArmDof> bodies;
  Eigen::Isometry3d tool_in_last;  // the tool frame in the last body's frame
  JointVector lower, upper, max_velocity, max_effort;
  std::array<int, kArmDof> joint_index{};  // into the description's joints
};

struct ArmData {
  std::array<Eigen::Isometry3d, kArmDof> frames;  // world pose of each body
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  Jacobian jacobian = Jacobian::Zero();
  // Recursive Newton-Euler scratch, in body frames.
  std::array<Eigen::Matrix3d, kArmDof> rotation;  // body i's axes in body i-1's frame
  std::array<Eigen::Vector3d, kArmDof> omega, omega_dot, accel, force, torque;
};

// World poses of the bodies and the tool (base frame = world).
const Eigen::Isometry3d& forward_kinematics(const ArmModel& m, ArmData& d, const JointVector& q);
// The tool's 6x7 Jacobian in the base frame, at the configuration of the last forward_kinematics.
const Jacobian& tool_jacobian(const ArmModel& m, ArmData& d);

// J'(q, qd) qd: the tool's acceleration (linear, angular; base frame) when qdd = 0, so that
// xdd = J qdd + J' qd. Needs the last forward_kinematics to have been at q.
Vector6 tool_bias_acceleration(const ArmModel& m, ArmData& d, const JointVector& q, const JointVector& qd);

// tau = M(q) qdd + C(q, qd) qd + G(q), gravity along -z of the base with `g` m/s^2.
JointVector inverse_dynamics(const ArmModel& m, ArmData& d, const JointVector& q, const JointVector& qd,
                             const JointVector& qdd, double g = 9.81);
JointVector gravity_torques(const ArmModel& m, ArmData& d, const JointVector& q, double g = 9.81);
// inverse_dynamics split into its gravity part G(q) and its motion part M qdd + C qd, one
// configuration shared (the limit check scales the second alone).
void split_inverse_dynamics(const ArmModel& m, ArmData& d, const JointVector& q, const JointVector& qd, const JointVector& qdd,
                            JointVector& gravity, JointVector& motion, double g = 9.81);
JointVector coriolis_torques(const ArmModel& m, ArmData& d, const JointVector& q, const JointVector& qd);
JointMatrix mass_matrix(const ArmModel& m, ArmData& d, const JointVector& q);

}  // namespace mimic::robot
