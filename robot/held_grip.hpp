#pragma once
// Where a closed gripper holds its object (docs/obstacles.md#the-gripper): anywhere the
// fingers' inner faces touch it and the palm does not stop it. A grasp closes wherever the
// hand happens to be on the object (a demonstrated hand closes as it lifts, so the pads meet
// the object low or high on its sides), so the held box (the one every plan steers, sizes and reports clearance with) is every place the object can
// sit in the grip: along the approach, from where its top meets the palm (or lies a side's
// height above the fingers' top, whichever is lower) down to a side's height below the
// fingertips. Across the fingers' line and along the fingers it is centred on the TCP, the
// fingers centre it as they close. Right by construction for any grasp of an object of that
// size, from the robot's own description, not from a scene.
#include "core/obstacles/gripper_shape.hpp"
#include "robot/robot_description.hpp"

namespace mimic::robot {

// `size`: the held object's sides in the TCP frame (x the fingers, y between the pads, z the
// approach). The box in the served gripper frame (as GripperShape::held). Throws
// std::runtime_error when the description has no link named tcp_link or its hand no fingers.
ToolBox held_box_in_grip(const RobotDescription& robot, const Vec3& size, const char* tcp_link = "panda_tcp");

}  // namespace mimic::robot
