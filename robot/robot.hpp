#pragma once
// A robot as Mimic knows it: its description (the URDF), the arm model from base to tool
// (kinematics and dynamics) and its limits. One value, shared by the server (trajectories within
// the limits), the client and the simulator (which stops where the robot would).
#include <string>

#include "robot/arm_model.hpp"
#include "robot/robot_description.hpp"
#include "robot/robot_limits.hpp"

namespace mimic::robot {

struct Robot {
  std::string name;
  RobotDescription description;
  ArmModel model;
  RobotLimits limits;

  // From a URDF and a limits document (robot/panda.limits.json's form). Throws InputError
  // naming the field at fault, std::runtime_error for a URDF it cannot use.
  static Robot load(const std::string& urdf_xml, const std::string& limits_json);
  // The Franka Emika Panda of robot/panda.urdf and robot/panda.limits.json, compiled in.
  static const Robot& panda();
};

// The limits document of the Panda as compiled in (robot/panda.limits.json).
const std::string& panda_limits_json();

}  // namespace mimic::robot
