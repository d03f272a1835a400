#pragma once
// What of the robot must clear an obstacle (docs/obstacles.md#the-gripper): the gripper's parts
// as boxes in the frame a trajectory's orientation names (the served gripper frame,
// robot/tool_frame.hpp), placed at the trajectory's position, and the object it holds, as a box
// it carries while closed. robot/gripper_shape.hpp builds the Panda's from its description.
#include <optional>
#include <vector>

#include "core/obstacles/obstacle_distance.hpp"

namespace mimic {

struct ToolBox {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  // in the served gripper frame
  Vec3 half_extents = Vec3::Zero();
};

struct GripperShape {
  std::vector<ToolBox> parts;   // always there
  std::optional<ToolBox> held;  // carried while the gripper is closed (a sample's gripper > 0.5)

  // The radius about the trajectory's point of a sphere holding every part and the held box.
  double reach() const;
  // The boxes in the base frame for a trajectory's position and orientation.
  void place(const Vec3& position, const Quat& orientation, bool closed, std::vector<OrientedBox>& out) const;
};

// Whether a sample's gripper value holds the object (the schedule's 0 open .. 1 closed).
inline bool gripper_closed(double gripper) { return gripper > 0.5; }

}  // namespace mimic
