#pragma once
// A robot's limits in one place: what its URDF states for each joint (position, velocity, torque)
// and what a URDF cannot say (joint acceleration, jerk and torque rate, the Cartesian limits of
// the tool, the control period), read from a data file per robot (robot/panda.limits.json,
// compiled in as the URDF is). docs/robot.md gives each number's source; another robot is
// another pair of files, not new code.
#include <array>
#include <string>

#include "robot/arm_model.hpp"

namespace mimic::robot {

// One kind of Cartesian motion (translation in m, rotation in rad) and its derivatives' limits.
struct CartesianLimits {
  double velocity = 0, acceleration = 0, jerk = 0;
};

struct RobotLimits {
  std::array<std::string, kArmDof> joint_names;
  JointVector lower, upper;       // rad
  JointVector velocity;           // rad/s
  JointVector acceleration;       // rad/s^2
  JointVector jerk;               // rad/s^3
  JointVector torque;             // Nm
  JointVector torque_rate;        // Nm/s
  CartesianLimits translation;    // m/s, m/s^2, m/s^3 of the tool
  CartesianLimits rotation;       // rad/s, rad/s^2, rad/s^3
  double control_period = 1e-3;   // s: the robot's control loop (a step from rest happens in one)
  // Planning: every joint kept this far inside its range (rad), and time scaling aims at this
  // fraction of each rate limit (the rest covers peaks between samples and tracking).
  double joint_position_margin = 0;
  double limit_fraction = 1;
};

}  // namespace mimic::robot
