#pragma once
// The robot's gripper as obstacles see it (core/obstacles/gripper_shape.hpp): the collision shapes of the
// link the TCP hangs from and of the links below it (the fingers, at their widest opening, the
// most room they take), from the robot's own description, so the shape that must clear an
// obstacle is the shape the simulator collides.
#include <optional>

#include "core/obstacles/gripper_shape.hpp"
#include "robot/robot_description.hpp"

namespace mimic::robot {

// The paper's sponge (9 x 6 x 4 cm, sim/scene.hpp) as the gripper holds it: its long side along
// the TCP's x (the hand's fingers). What a request holds when it says nothing.
Vec3 default_held_size();

// `held`: the held object's sides in the TCP frame (x the fingers, y between the pads, z the
// approach), boxed wherever a grasp can hold it (robot/held_grip.hpp); none: nothing is held.
// Throws std::runtime_error when the description has no link named tcp_link (or, holding, its
// hand has no fingers).
GripperShape gripper_shape(const RobotDescription& robot, const std::optional<Vec3>& held,
                           const char* tcp_link = "panda_tcp");

}  // namespace mimic::robot
